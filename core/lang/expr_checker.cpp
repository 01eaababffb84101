#include "lang/check_context.h"

#include <string_view>

namespace yalta::lang::detail {

namespace {

// What the checker can tell of an expression's value without running it.
enum class Type { Unknown, Number, String, Boolean, Vector };

const char *typeName(Type type) {
    switch (type) {
    case Type::Number:
        return "a number";
    case Type::String:
        return "a string";
    case Type::Boolean:
        return "a truth value";
    case Type::Vector:
        return "a vector";
    case Type::Unknown:
        break;
    }
    return "a value";
}

struct Signature {
    std::string_view head;
    int minArgs;
    int maxArgs; // -1: no limit
    const char *arityText;
};

constexpr Signature kSignatures[] = {
    {"+", 1, -1, "one or more arguments"},
    {"*", 1, -1, "one or more arguments"},
    {"-", 1, 2, "one or two arguments"},
    {"/", 2, 2, "two arguments"},
    {"<", 2, 2, "two arguments"},
    {"<=", 2, 2, "two arguments"},
    {"=", 2, 2, "two arguments"},
    {"!=", 2, 2, "two arguments"},
    {">=", 2, 2, "two arguments"},
    {">", 2, 2, "two arguments"},
    {"and", 1, -1, "one or more arguments"},
    {"or", 1, -1, "one or more arguments"},
    {"not", 1, 1, "one argument"},
    {"vec", 3, 3, "three arguments"},
    {"dist", 2, 2, "two arguments"},
    {"norm", 1, 1, "one argument"},
    {"min", 1, -1, "one or more arguments"},
    {"max", 1, -1, "one or more arguments"},
    {"abs", 1, 1, "one argument"},
    {"attr", 2, 2, "two arguments"},
};

const Signature *findSignature(std::string_view head) {
    for (const Signature &s : kSignatures)
        if (s.head == head)
            return &s;
    return nullptr;
}

bool isArithmetic(std::string_view h) {
    return h == "+" || h == "-" || h == "*" || h == "/" || h == "min" || h == "max" || h == "abs";
}

bool isOrdering(std::string_view h) {
    return h == "<" || h == "<=" || h == ">=" || h == ">";
}

class ExprChecker {
public:
    ExprChecker(CheckContext &ctx, const Scope &scope)
        : m_ctx(ctx)
        , m_scope(scope) {}

    Type check(const Expr &e);

private:
    void expect(const Expr &arg,
                Type actual,
                std::initializer_list<Type> allowed,
                std::string_view what);
    Type call(const Expr &e);

    CheckContext &m_ctx;
    const Scope &m_scope;
};

void ExprChecker::expect(const Expr &arg,
                         Type actual,
                         std::initializer_list<Type> allowed,
                         std::string_view what) {
    if (actual == Type::Unknown)
        return;
    for (Type t : allowed)
        if (t == actual)
            return;
    m_ctx.error(arg.pos, std::string(what) + " needs " + typeName(*allowed.begin()) + ", found "
                             + typeName(actual));
}

Type ExprChecker::check(const Expr &e) {
    switch (e.kind) {
    case ExprKind::Number:
        return Type::Number;
    case ExprKind::String:
        return Type::String;
    case ExprKind::Boolean:
        return Type::Boolean;
    case ExprKind::DataRef:
        return Type::Unknown;
    case ExprKind::Param:
        if (!m_scope.hasParam(e.text))
            m_ctx.error(e.pos, "unknown parameter '" + e.text + "' (" + m_scope.describe()
                                   + " has no such parameter; write a constant as a string: \""
                                   + e.text + "\")");
        return Type::Unknown;
    case ExprKind::Call:
        return call(e);
    }
    return Type::Unknown;
}

Type ExprChecker::call(const Expr &e) {
    std::vector<Type> types;
    types.reserve(e.args.size());
    for (const Expr &arg : e.args)
        types.push_back(check(arg));
    int count = static_cast<int>(e.args.size());
    if (const Signature *sig = findSignature(e.text)) {
        if (count < sig->minArgs || (sig->maxArgs >= 0 && count > sig->maxArgs)) {
            m_ctx.error(e.pos, "'" + e.text + "' takes " + sig->arityText + ", found "
                                   + std::to_string(count));
            return Type::Unknown;
        }
        std::string what = "'" + e.text + "'";
        const std::string_view h = e.text;
        for (std::size_t i = 0; i < e.args.size(); ++i) {
            if (isArithmetic(h) || isOrdering(h) || h == "vec")
                expect(e.args[i], types[i], {Type::Number}, what);
            else if (h == "and" || h == "or" || h == "not")
                expect(e.args[i], types[i], {Type::Boolean}, what);
            else if (h == "dist")
                expect(e.args[i], types[i], {Type::Vector, Type::String}, what);
            else if (h == "norm")
                expect(e.args[i], types[i], {Type::Vector}, what);
            else if (h == "attr")
                expect(e.args[i], types[i], {Type::String}, what);
        }
        if (isArithmetic(h) || h == "dist" || h == "norm")
            return Type::Number;
        if (h == "vec")
            return Type::Vector;
        if (h == "attr")
            return Type::Unknown;
        return Type::Boolean;
    }
    auto relation = m_ctx.relations.find(e.text);
    if (relation == m_ctx.relations.end()) {
        m_ctx.error(e.pos, "unknown relation '" + e.text
                               + "' (not an operator, a function or a declared relation)");
        return Type::Unknown;
    }
    int arity = relation->second.decl->arity;
    if (arity >= 0 && count != arity)
        m_ctx.error(e.pos, "relation '" + e.text + "' takes " + std::to_string(arity) + " argument"
                               + (arity == 1 ? "" : "s") + ", found " + std::to_string(count));
    return Type::Boolean;
}

} // namespace

void checkExpr(CheckContext &ctx, const Expr &expr, const Scope &scope) {
    ExprChecker(ctx, scope).check(expr);
}

void collectParams(const Expr &expr, std::vector<const Expr *> &out) {
    if (expr.kind == ExprKind::Param)
        out.push_back(&expr);
    for (const Expr &arg : expr.args)
        collectParams(arg, out);
}

void checkEffects(CheckContext &ctx,
                  const std::vector<Effect> &effects,
                  const Scope &scope,
                  EffectPlace place) {
    for (const Effect &effect : effects) {
        switch (effect.kind) {
        case EffectKind::Add:
        case EffectKind::Del:
            if (effect.expr.kind != ExprKind::Call || findSignature(effect.expr.text)) {
                ctx.error(effect.expr.pos, std::string("'") + effectKeyword(effect.kind)
                                               + "' takes a fact (RELATION ARG ...)");
                break;
            }
            checkExpr(ctx, effect.expr, scope);
            break;
        case EffectKind::Set:
            checkExpr(ctx, effect.expr, scope);
            break;
        case EffectKind::Stop:
        case EffectKind::End:
            if (place != EffectPlace::ClassRule) {
                ctx.error(effect.pos, std::string("(") + effectKeyword(effect.kind)
                                          + ") belongs to a class's rules only (it acts on the "
                                            "running action)");
            } else if (effect.kind == EffectKind::End && scope.owner
                       && scope.owner->kind != ClassKind::Continuous) {
                ctx.error(effect.pos, "(end) ends a continuous action; class '"
                                          + scope.owner->name.text + "' is not continuous");
            }
            break;
        case EffectKind::Backup: {
            auto it = ctx.actions.find(effect.text);
            if (it == ctx.actions.end()) {
                ctx.error(effect.textPos, "unknown action '" + effect.text + "'");
                break;
            }
            it->second.used = true;
            const ClassDecl *cls = ctx.classOf(*it->second.decl);
            if (cls && cls->kind != ClassKind::Composite)
                ctx.error(effect.textPos,
                          "backup '" + effect.text + "' must be a composite action (class '"
                              + cls->name.text + "' is " + classKindName(*cls->kind) + ")");
            break;
        }
        case EffectKind::Alarm:
        case EffectKind::Interrupt:
            break;
        }
    }
}

} // namespace yalta::lang::detail
