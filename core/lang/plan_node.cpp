#include "lang/plan_node.h"

namespace yalta::lang {

const Comments CommentBox::kNone;

CommentBox::CommentBox(const CommentBox &other)
    : m_box(other.m_box ? std::make_unique<Lines>(*other.m_box) : nullptr) {}

CommentBox &CommentBox::operator=(const CommentBox &other) {
    if (this != &other)
        m_box = other.m_box ? std::make_unique<Lines>(*other.m_box) : nullptr;
    return *this;
}

CommentBox::Lines &CommentBox::box() {
    if (!m_box)
        m_box = std::make_unique<Lines>();
    return *m_box;
}

bool CommentBox::operator==(const CommentBox &other) const {
    return leading() == other.leading() && trailing() == other.trailing();
}

Node Node::seq(std::vector<Node> instructions) {
    Node node;
    node.kind = NodeKind::Seq;
    node.children = std::move(instructions);
    return node;
}

const char *stateName(State state) {
    switch (state) {
    case State::Nil:
        return "nil";
    case State::Begin:
        return "begin";
    case State::Delay:
        return "delay";
    case State::Await:
        return "await";
    case State::Armed:
        return "armed";
    case State::Exec:
        return "exec";
    case State::Final:
        return "final";
    case State::Trap:
        return "trap";
    }
    return "?";
}

const char *nodeKeyword(NodeKind kind) {
    switch (kind) {
    case NodeKind::Seq:
        return "seq";
    case NodeKind::Alt:
        return "alt";
    case NodeKind::Par:
        return "par";
    case NodeKind::Cond:
        return "cond";
    case NodeKind::Act:
        return "act";
    case NodeKind::React:
        return "react";
    case NodeKind::Tq:
        return "tq";
    case NodeKind::Nothing:
        return "nothing";
    }
    return "?";
}

const char *actTypeName(ActType type) {
    switch (type) {
    case ActType::Atom:
        return "ActAtom";
    case ActType::Cont:
        return "ActCont";
    case ActType::Comp:
        return "ActComp";
    }
    return "?";
}

State initialState(NodeKind kind) {
    return kind == NodeKind::Par || kind == NodeKind::Alt ? State::Begin : State::Nil;
}

void assignIds(Node &root, const std::string &rootId) {
    root.id = rootId;
    for (std::size_t i = 0; i < root.children.size(); ++i)
        assignIds(root.children[i], rootId + '.' + std::to_string(i));
}

} // namespace yalta::lang
