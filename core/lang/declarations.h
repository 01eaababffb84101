#pragma once

#include "lang/expr.h"
#include "lang/plan_node.h"
#include "lang/source_pos.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace yalta::lang {

// `(P EXPR)`: an actual parameter, a plan parameter or a primitive argument.
struct Binding {
    Name name;
    Expr value;

    bool operator==(const Binding &other) const = default;
};

struct Header {
    int version = 1;
    SourcePos pos;
    Comments comments;

    bool operator==(const Header &other) const = default;
};

struct RelationDecl {
    Name name;
    int arity = 0;
    SourcePos pos;
    Comments comments;

    bool operator==(const RelationDecl &other) const = default;
};

struct EventDecl {
    Name name;
    std::string description;
    SourcePos pos;
    Comments comments;

    bool operator==(const EventDecl &other) const = default;
};

struct ConditionDecl {
    Name name;
    Expr expr;
    SourcePos pos;
    Comments comments;

    bool operator==(const ConditionDecl &other) const = default;
};

struct Rule {
    Name name;
    Expr when;
    std::vector<Effect> then;
    SourcePos pos;
    Comments comments;

    bool operator==(const Rule &other) const = default;
};

struct ActionDecl {
    Name name;
    Name className;
    std::vector<Binding> actuals;
    SourcePos pos;
    Comments comments;

    bool operator==(const ActionDecl &other) const = default;
};

enum class SyncKind { Before, With };

struct SyncRule {
    SyncKind kind = SyncKind::Before;
    Name first;
    Name second;
    SourcePos pos;

    bool operator==(const SyncRule &other) const = default;
};

struct SyncDecl {
    Name name;
    std::vector<SyncRule> rules;
    SourcePos pos;
    Comments comments;

    bool operator==(const SyncDecl &other) const = default;
};

enum class ClassKind { Atomic, Continuous, Composite };
enum class Mode { Auto, Semi, Manual };

struct Duration {
    double min = 0.0;
    double max = 0.0; // +infinity for `inf`

    bool operator==(const Duration &other) const = default;
};

struct Primitive {
    Name name;
    std::vector<Binding> args;

    bool operator==(const Primitive &other) const = default;
};

// The single-valued clauses of a class, in printing order; each keeps its place and the
// comments above it. Rules, local actions and syncs carry their own.
enum class ClassClause { Kind, Params, Duration, Mode, Primitive, Pre, Effects, Body, Count };

struct ClassDecl {
    Name name;
    SourcePos pos;
    Comments comments;
    Comments trailing;
    std::array<SourcePos, static_cast<int>(ClassClause::Count)> clausePos{};
    std::array<Comments, static_cast<int>(ClassClause::Count)> clauseComments{};

    std::optional<ClassKind> kind;
    std::vector<Name> params;
    std::optional<Duration> duration;
    std::optional<Mode> mode;
    std::optional<Primitive> primitive;
    std::vector<Expr> pre;
    std::vector<Rule> rules;
    std::vector<Effect> effects;
    std::vector<ActionDecl> actions; // composite only: local instances
    std::vector<SyncDecl> syncs;     // composite only
    std::optional<Node> body;        // composite only: a Seq

    SourcePos clause(ClassClause c) const { return clausePos[static_cast<int>(c)]; }
    bool hasParam(const std::string &param) const;
    bool operator==(const ClassDecl &other) const = default;
};

struct PlanDecl {
    Name name;
    std::vector<Binding> params;
    Node body; // a Seq
    SourcePos pos;
    SourcePos paramsPos;
    Comments comments;
    Comments trailing;

    bool operator==(const PlanDecl &other) const = default;
};

// A generic S-expression, kept as read: the inner shape of `(checkpoint ...)` belongs to
// the interpreter (semantics.md §8), so the language layer only carries it through.
struct SExpr {
    enum class Kind { List, Symbol, Number, String, DataRef };
    Kind kind = Kind::List;
    std::string text; // Symbol/DataRef: as written (DataRef without '*'); String: the value
    double number = 0.0;
    SourcePos pos;
    std::vector<SExpr> items;

    bool operator==(const SExpr &other) const = default;
};

struct Checkpoint {
    std::vector<SExpr> items; // the forms after the `checkpoint` keyword
    SourcePos pos;
    Comments comments;

    bool operator==(const Checkpoint &other) const = default;
};

const char *classKindName(ClassKind kind);
const char *modeName(Mode mode);
const char *clauseKeyword(ClassClause clause);

} // namespace yalta::lang
