#include "editor/diagnostic_node.h"

#include "editor/commands/node_path.h"

#include <optional>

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

// The first place after `after` where something other than the body starts: a top-level
// declaration, the plan, or a clause of the body's own class (a body need not come last).
// Nodes keep only where they start, so that is where the body's text ends.
std::optional<lang::SourcePos> nextStartAfter(const lang::Program &program,
                                              const lang::ClassDecl &owner,
                                              const lang::SourcePos &after) {
    std::optional<lang::SourcePos> next;
    const auto consider = [&](const lang::SourcePos &pos) {
        if (pos.known() && after < pos && (!next || pos < *next))
            next = pos;
    };
    const auto considerAll = [&](const auto &decls) {
        for (const auto &decl : decls)
            consider(decl.pos);
    };
    considerAll(program.relations);
    considerAll(program.events);
    considerAll(program.conditions);
    considerAll(program.classes);
    considerAll(program.actions);
    considerAll(program.syncs);
    considerAll(program.rules);
    if (program.plan)
        consider(program.plan->pos);
    if (program.checkpoint)
        consider(program.checkpoint->pos);
    considerAll(owner.actions);
    considerAll(owner.syncs);
    considerAll(owner.rules);
    for (const lang::SourcePos &clause : owner.clausePos)
        consider(clause);
    return next;
}

std::string bodyNodeAt(const lang::Program &program, const lang::SourcePos &pos) {
    for (const lang::ClassDecl &cls : program.classes) {
        if (!cls.body || !cls.body->pos.known() || pos < cls.body->pos)
            continue;
        const std::optional<lang::SourcePos> end = nextStartAfter(program, cls, cls.body->pos);
        if (end && !(pos < *end))
            continue;
        const lang::Node *found = &*cls.body;
        findLastBefore(*cls.body, pos, found);
        return commands::bodyNodeId(cls.name.text, found->id);
    }
    return {};
}

} // namespace

std::string diagnosticNodeId(const lang::Program &program, const lang::SourcePos &pos) {
    if (!pos.known())
        return {};
    if (program.checkpoint && program.checkpoint->pos.known() && !(pos < program.checkpoint->pos))
        return {};
    if (!program.plan || !program.plan->pos.known() || pos < program.plan->pos)
        return bodyNodeAt(program, pos);
    const lang::Node *found = &program.plan->body;
    findLastBefore(program.plan->body, pos, found);
    return found->id;
}

} // namespace yalta::editor
