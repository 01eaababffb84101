#pragma once

#include "lang/declarations.h"

#include <optional>
#include <vector>

namespace yalta::lang {

// One `.yalta` file: its declarations in input order within each kind, the plan, and for
// a checkpoint its context. Plain data, owned by whoever parsed it (the CLI, a
// PlanDocument, the interpreter's loader).
struct Program {
    std::optional<Header> header;
    std::vector<RelationDecl> relations;
    std::vector<EventDecl> events;
    std::vector<ConditionDecl> conditions;
    std::vector<ClassDecl> classes;
    std::vector<ActionDecl> actions;
    std::vector<SyncDecl> syncs;
    std::vector<Rule> rules; // plan-wide rules
    std::optional<PlanDecl> plan;
    std::optional<Checkpoint> checkpoint;
    Comments trailing; // comments after the last form

    bool isCheckpoint() const { return checkpoint.has_value(); }
    const ClassDecl *findClass(const std::string &name) const;
    const ActionDecl *findAction(const std::string &name) const;
    const SyncDecl *findSync(const std::string &name) const;

    bool operator==(const Program &other) const = default;
};

} // namespace yalta::lang
