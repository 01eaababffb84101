#include "editor/commands/term_insertion.h"

#include "editor/commands/node_path.h"

namespace yalta::editor::commands {

namespace {

using Kind = InsertionTarget::Kind;

void appendFlattened(std::vector<lang::Node> &out, lang::Node node) {
    if (node.kind != lang::NodeKind::Seq) {
        out.push_back(std::move(node));
        return;
    }
    for (lang::Node &child : node.children)
        appendFlattened(out, std::move(child));
}

bool isBranching(const lang::Node &node) {
    return node.kind == lang::NodeKind::Par || node.kind == lang::NodeKind::Cond
           || node.kind == lang::NodeKind::Alt;
}

} // namespace

lang::Guard newBranchGuard(const lang::Program &program) {
    lang::Guard guard;
    guard.condition.text =
        program.conditions.empty() ? std::string("T") : program.conditions.front().name.text;
    return guard;
}

std::optional<InsertionTarget> insertionAfter(const lang::Program &program,
                                              const std::string &rootId,
                                              const std::string &selectedId) {
    const lang::Node *root = rootId.empty() ? nullptr : findTermNode(program, rootId);
    if (!root)
        return std::nullopt;
    InsertionTarget target{Kind::Instruction, rootId, root->children.size()};
    const lang::Node *node = selectedId.empty() ? nullptr : findTermNode(program, selectedId);
    const std::optional<ChildPlace> place = placeOf(selectedId);
    if (node && node->kind == lang::NodeKind::Seq) {
        target.containerId = selectedId;
        target.index = node->children.size();
    } else if (node && place) {
        const lang::Node *parent = findTermNode(program, place->parentId);
        if (parent && parent->kind == lang::NodeKind::Seq) {
            target.containerId = place->parentId;
            target.index = place->index + 1;
        }
    }
    return target;
}

bool targetExists(const lang::Node &root, const InsertionTarget &target) {
    const lang::Node *container = findNode(root, target.containerId);
    if (!container)
        return false;
    switch (target.kind) {
    case Kind::Instruction:
        return container->kind == lang::NodeKind::Seq && target.index <= container->children.size();
    case Kind::Body:
        return container->kind == lang::NodeKind::Seq && target.index == 0
               && container->children.size() == 1
               && container->children.front().kind == lang::NodeKind::Nothing;
    case Kind::Branch:
        return isBranching(*container) && target.index <= container->children.size();
    }
    return false;
}

void insertAt(lang::Node &root,
              const InsertionTarget &target,
              std::vector<lang::Node> instructions,
              const std::optional<lang::Guard> &guard) {
    std::vector<lang::Node> flat;
    for (lang::Node &node : instructions)
        appendFlattened(flat, std::move(node));
    if (flat.empty())
        flat.emplace_back(); // an empty branch still holds `nothing`
    lang::Node *container = findNode(root, target.containerId);
    if (!container)
        return;
    const auto at = static_cast<std::ptrdiff_t>(target.index);
    switch (target.kind) {
    case Kind::Instruction:
        container->children.insert(container->children.begin() + at,
                                   std::make_move_iterator(flat.begin()),
                                   std::make_move_iterator(flat.end()));
        break;
    case Kind::Body:
        container->children = std::move(flat);
        break;
    case Kind::Branch: {
        container->children.insert(container->children.begin() + at,
                                   lang::Node::seq(std::move(flat)));
        if (container->kind == lang::NodeKind::Cond) {
            lang::Guard otherwise;
            otherwise.condition.text = "T";
            container->guards.insert(container->guards.begin() + at, guard.value_or(otherwise));
        }
        break;
    }
    }
}

} // namespace yalta::editor::commands
