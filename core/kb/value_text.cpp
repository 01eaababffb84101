#include "kb/value_text.h"

#include "expr/evaluator.h"
#include "lang/parse_parts.h"

#include <string>

namespace yalta::kb {

namespace {

std::string at(const lang::SourcePos &pos, const std::string &message) {
    return "column " + std::to_string(pos.column) + ": " + message;
}

// Exactly one expression, or the first syntax error with its column.
Result<lang::Expr> parseOne(std::string_view text) {
    lang::Diagnostics diagnostics;
    lang::TokenCursor cursor(text, diagnostics);
    if (cursor.kind() == lang::TokenKind::End)
        return Result<lang::Expr>::failure("empty: type a value such as 0.3, \"name\" or "
                                           "(vec 0 0 0)");
    std::optional<lang::Expr> expr = lang::detail::parseExpr(cursor);
    if (expr && cursor.kind() != lang::TokenKind::End)
        cursor.unexpected("the end of the value");
    for (const lang::Diagnostic &d : diagnostics)
        if (d.severity == lang::Severity::Error)
            return Result<lang::Expr>::failure(at(d.pos, d.message));
    if (!expr)
        return Result<lang::Expr>::failure("not an expression");
    return Result<lang::Expr>::success(std::move(*expr));
}

Result<expr::Value> evaluateTyped(const lang::Expr &expr, const expr::DataSource &data) {
    const expr::EvalScope noParameters;
    Result<expr::Value> value = expr::evaluate(expr, noParameters, data);
    if (!value) {
        std::string message = value.error();
        // The operator's text has no parameters: a bare word is most often a name.
        if (expr.kind == lang::ExprKind::Param)
            message += " (write a name as a string: \"" + expr.text + "\")";
        return Result<expr::Value>::failure(at(expr.pos, message));
    }
    return value;
}

} // namespace

Result<expr::Value> parseValueText(std::string_view text, const expr::DataSource &data) {
    Result<lang::Expr> expr = parseOne(text);
    if (!expr)
        return Result<expr::Value>::failure(expr.error());
    return evaluateTyped(expr.value(), data);
}

Result<Fact> parseFactText(std::string_view text, const expr::DataSource &data) {
    Result<lang::Expr> expr = parseOne(text);
    if (!expr)
        return Result<Fact>::failure(expr.error());
    const lang::Expr &call = expr.value();
    if (call.kind != lang::ExprKind::Call)
        return Result<Fact>::failure(
            at(call.pos, "a fact is a list (RELATION ARG ...), such as (free \"bras1\")"));
    Fact fact;
    fact.relation = call.text;
    for (const lang::Expr &arg : call.args) {
        Result<expr::Value> value = evaluateTyped(arg, data);
        if (!value)
            return Result<Fact>::failure(value.error());
        fact.args.push_back(std::move(value).value());
    }
    return Result<Fact>::success(std::move(fact));
}

} // namespace yalta::kb
