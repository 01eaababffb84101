#include "editor/diagnostic_node.h"

namespace yalta::editor {

namespace {

// Preorder is text order: the last node starting at or before pos is the innermost one
// holding it, and once a node starts after pos every later one does too.
bool findLastBefore(const lang::Node &node, const lang::SourcePos &pos, const lang::Node *&found) {
    if (node.pos.known()) {
        if (pos < node.pos)
            return false;
        found = &node;
    }
    for (const lang::Node &child : node.children)
        if (!findLastBefore(child, pos, found))
            return false;
    return true;
}

} // namespace

std::string diagnosticNodeId(const lang::Program &program, const lang::SourcePos &pos) {
    if (!program.plan || !pos.known() || !program.plan->pos.known() || pos < program.plan->pos)
        return {};
    if (program.checkpoint && program.checkpoint->pos.known() && !(pos < program.checkpoint->pos))
        return {};
    const lang::Node *found = &program.plan->body;
    findLastBefore(program.plan->body, pos, found);
    return found->id;
}

} // namespace yalta::editor
