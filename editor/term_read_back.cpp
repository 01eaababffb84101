#include "editor/term_read_back.h"

#include "lang/parser.h"
#include "lang/printer.h"

#include <algorithm>

namespace yalta::editor {

namespace {

int heightOf(const lang::Node &node) {
    int height = 0;
    for (const lang::Node &child : node.children)
        height = std::max(height, heightOf(child));
    return height + 1;
}

} // namespace

bool readsBackAsItself(const lang::Node &node, const lang::Node *parent, int depth) {
    using lang::NodeKind;
    // The reader makes the plan's body and every branch a seq, and flattens a seq in a seq.
    const bool seq = node.kind == NodeKind::Seq;
    if (!parent ? !seq : (parent->kind == NodeKind::Seq ? seq : !seq))
        return false;
    // (plan ...) and the body's seq, the node's lists, a guard's: within the limit by a
    // margin, since the node is read apart from its ancestors here.
    if (depth + heightOf(node) + 4 > lang::kMaxNesting)
        return false;
    const std::string text = lang::printNode(node);
    lang::ParseResult read =
        lang::parse("(plan p (params)\n" + (seq ? text : "(seq\n" + text + ")") + ")\n");
    if (read.refused || !read.diagnostics.empty() || !read.program.plan)
        return false;
    lang::Node &body = read.program.plan->body;
    if (!seq && body.children.size() != 1)
        return false;
    lang::Node back = seq ? std::move(body) : std::move(body.children.front());
    lang::assignIds(back, node.id);
    return back == node;
}

} // namespace yalta::editor
