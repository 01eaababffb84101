#pragma once

// Shared state of one run of the checker (checker.cpp, expr_checker.cpp,
// term_checker.cpp): the program's name tables, what has been used, and the findings.

#include "lang/diagnostic.h"
#include "lang/name_table.h"
#include "lang/program.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::lang::detail {

// A declaration in a name table, with what its uses have shown: whether anything names
// it, and for an action instance where the plan term first runs it.
template<class Decl>
struct Entry {
    const Decl *decl = nullptr;
    bool used = false;
    SourcePos firstRun;
};

template<class Decl>
using Table = NameTable<Entry<Decl>>;

// Where an expression or a plan term stands: the main plan, or a composite class body.
struct Scope {
    const ClassDecl *owner = nullptr; // null: the main plan
    const PlanDecl *plan = nullptr;
    // The action instances this scope's term may name.
    Table<ActionDecl> *actions = nullptr;
    Table<SyncDecl> *syncs = nullptr;
    bool anyParam = false; // a condition's declaration: its parameters are checked at each use

    bool hasParam(const std::string &name) const;
    std::string describe() const; // "plan 'p'" or "class 'c'"
};

// What may appear in an expression or an effect list.
enum class EffectPlace { ClassRule, ClassEffects, PlanRule };

struct CheckContext {
    explicit CheckContext(const Program &p)
        : program(p) {}

    const Program &program;
    Diagnostics diagnostics;

    Table<RelationDecl> relations;
    Table<EventDecl> events;
    Table<ConditionDecl> conditions;
    Table<ClassDecl> classes;
    Table<ActionDecl> actions;
    Table<SyncDecl> syncs;
    // Local instances and sync graphs of each class, by class.
    std::unordered_map<const ClassDecl *, Table<ActionDecl>> localActions;
    std::unordered_map<const ClassDecl *, Table<SyncDecl>> localSyncs;

    void error(SourcePos pos, std::string message) {
        diagnostics.push_back({Severity::Error, pos, std::move(message)});
    }
    void warning(SourcePos pos, std::string message) {
        diagnostics.push_back({Severity::Warning, pos, std::move(message)});
    }
    // The class of an action instance, marked used; null if unknown.
    const ClassDecl *classOf(const ActionDecl &action);
};

// expr_checker.cpp
void checkExpr(CheckContext &ctx, const Expr &expr, const Scope &scope);
void checkEffects(CheckContext &ctx,
                  const std::vector<Effect> &effects,
                  const Scope &scope,
                  EffectPlace place);
// The parameters an expression names, in order of appearance.
void collectParams(const Expr &expr, std::vector<const Expr *> &out);

// term_checker.cpp
void checkTerm(CheckContext &ctx, const Node &root, const Scope &scope);

std::string lineRef(SourcePos pos); // "line N"

} // namespace yalta::lang::detail
