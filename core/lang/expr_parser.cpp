#include "lang/parse_parts.h"

namespace yalta::lang::detail {

namespace {

bool isOperatorSymbol(std::string_view s) {
    return !s.empty()
           && !((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z') || s[0] == '_');
}

} // namespace

// EXPR ::= NUMBER | STRING | true | false | PARAM | *PATH | (HEAD EXPR ...)
std::optional<Expr> parseExpr(TokenCursor &cursor) {
    const Token &token = cursor.token();
    Expr expr;
    expr.pos = token.pos;
    switch (token.kind) {
    case TokenKind::Number:
        expr.kind = ExprKind::Number;
        expr.number = token.number;
        if (token.malformed) {
            cursor.advance();
            return std::nullopt;
        }
        cursor.advance();
        return expr;
    case TokenKind::String:
        expr.kind = ExprKind::String;
        expr.text = token.value;
        cursor.advance();
        return expr;
    case TokenKind::DataRef:
        expr.kind = ExprKind::DataRef;
        expr.text = std::string(token.text);
        cursor.advance();
        return expr;
    case TokenKind::Symbol:
        if (token.text == "true" || token.text == "false") {
            expr.kind = ExprKind::Boolean;
            expr.boolean = token.text == "true";
        } else if (isOperatorSymbol(token.text)) {
            cursor.error(token.pos, "operator '" + std::string(token.text)
                                        + "' outside a list: write (" + std::string(token.text)
                                        + " ...)");
            cursor.advance();
            return std::nullopt;
        } else {
            expr.kind = ExprKind::Param;
            expr.text = std::string(token.text);
        }
        cursor.advance();
        return expr;
    case TokenKind::Open: {
        TokenCursor::Frame frame = cursor.enter();
        if (cursor.kind() != TokenKind::Symbol) {
            cursor.unexpected("an operator, a function or a relation name");
            cursor.skipRest(frame);
            return std::nullopt;
        }
        expr.kind = ExprKind::Call;
        expr.text = std::string(cursor.token().text);
        cursor.advance();
        bool ok = true;
        while (!cursor.atListEnd()) {
            std::optional<Expr> arg = parseExpr(cursor);
            if (arg)
                expr.args.push_back(std::move(*arg));
            else
                ok = false;
        }
        cursor.leave(frame, "of the expression");
        if (!ok)
            return std::nullopt;
        return expr;
    }
    default:
        cursor.unexpected("an expression");
        return std::nullopt;
    }
}

std::optional<Effect> parseEffect(TokenCursor &cursor) {
    if (cursor.kind() != TokenKind::Open) {
        cursor.unexpected("an effect such as (add (REL ...)) or (alarm \"...\")");
        cursor.skipItem();
        return std::nullopt;
    }
    Effect effect;
    effect.pos = cursor.token().pos;
    TokenCursor::Frame frame = cursor.enter();
    if (cursor.kind() != TokenKind::Symbol) {
        cursor.unexpected("an effect keyword (add del set alarm stop end backup interrupt)");
        cursor.skipRest(frame);
        return std::nullopt;
    }
    std::string head(cursor.token().text);
    SourcePos headPos = cursor.token().pos;
    cursor.advance();
    bool ok = true;
    if (head == "add" || head == "del") {
        effect.kind = head == "add" ? EffectKind::Add : EffectKind::Del;
        if (cursor.kind() != TokenKind::Open) {
            cursor.unexpected("a fact (REL EXPR ...) after '" + head + "'");
            ok = false;
        } else {
            std::optional<Expr> fact = parseExpr(cursor);
            ok = fact.has_value();
            if (fact)
                effect.expr = std::move(*fact);
        }
    } else if (head == "set") {
        effect.kind = EffectKind::Set;
        if (cursor.kind() != TokenKind::DataRef) {
            cursor.unexpected("a data reference *PATH after 'set'");
            ok = false;
        } else {
            effect.text = std::string(cursor.token().text);
            effect.textPos = cursor.token().pos;
            cursor.advance();
            std::optional<Expr> value = parseExpr(cursor);
            ok = value.has_value();
            if (value)
                effect.expr = std::move(*value);
        }
    } else if (head == "alarm") {
        effect.kind = EffectKind::Alarm;
        if (cursor.kind() != TokenKind::String) {
            cursor.unexpected("a message string after 'alarm'");
            ok = false;
        } else {
            effect.text = cursor.token().value;
            effect.textPos = cursor.token().pos;
            cursor.advance();
        }
    } else if (head == "backup") {
        effect.kind = EffectKind::Backup;
        std::optional<Name> action = cursor.name("an action name after 'backup'");
        ok = action.has_value();
        if (action) {
            effect.text = action->text;
            effect.textPos = action->pos;
        }
    } else if (head == "stop") {
        effect.kind = EffectKind::Stop;
    } else if (head == "end") {
        effect.kind = EffectKind::End;
    } else if (head == "interrupt") {
        effect.kind = EffectKind::Interrupt;
    } else {
        cursor.error(headPos, "unknown effect '" + head
                                  + "' (expected add, del, set, alarm, stop, end, backup or "
                                    "interrupt)");
        cursor.skipRest(frame);
        return std::nullopt;
    }
    if (!ok) {
        cursor.skipRest(frame);
        return std::nullopt;
    }
    cursor.leave(frame, "of '" + head + "' (too many arguments)");
    return effect;
}

std::vector<Effect> parseEffectList(TokenCursor &cursor) {
    std::vector<Effect> effects;
    while (!cursor.atListEnd()) {
        if (std::optional<Effect> effect = parseEffect(cursor))
            effects.push_back(std::move(*effect));
    }
    return effects;
}

std::optional<Binding> parseBinding(TokenCursor &cursor, std::string_view what) {
    if (cursor.kind() != TokenKind::Open) {
        cursor.unexpected(std::string(what) + " (NAME EXPR)");
        cursor.skipItem();
        return std::nullopt;
    }
    TokenCursor::Frame frame = cursor.enter();
    std::optional<Name> name = cursor.name("a parameter name");
    if (!name) {
        cursor.skipRest(frame);
        return std::nullopt;
    }
    if (cursor.atListEnd()) {
        cursor.unexpected("a value for '" + name->text + "'");
        cursor.skipRest(frame);
        return std::nullopt;
    }
    std::optional<Expr> value = parseExpr(cursor);
    if (!value) {
        cursor.skipRest(frame);
        return std::nullopt;
    }
    cursor.leave(frame, "of parameter '" + name->text + "' (one value only)");
    return Binding{std::move(*name), std::move(*value)};
}

// (rule NAME (when EXPR) (then EFFECT ...))
std::optional<Rule>
parseRuleBody(TokenCursor &cursor, const TokenCursor::Frame &frame, SourcePos pos) {
    Rule rule;
    rule.pos = pos;
    std::optional<Name> name = cursor.name("a rule name");
    if (!name) {
        cursor.skipRest(frame);
        return std::nullopt;
    }
    rule.name = std::move(*name);
    bool haveWhen = false;
    bool haveThen = false;
    bool ok = true;
    while (!cursor.atListEnd()) {
        if (cursor.kind() != TokenKind::Open) {
            cursor.unexpected("(when EXPR) or (then EFFECT ...) in rule '" + rule.name.text + "'");
            cursor.skipItem();
            ok = false;
            continue;
        }
        TokenCursor::Frame clause = cursor.enter();
        if (cursor.isSymbol("when") && !haveWhen) {
            cursor.advance();
            haveWhen = true;
            std::optional<Expr> when = parseExpr(cursor);
            if (when)
                rule.when = std::move(*when);
            else
                ok = false;
            cursor.leave(clause, "of 'when' (one expression only)");
        } else if (cursor.isSymbol("then") && !haveThen) {
            cursor.advance();
            haveThen = true;
            rule.then = parseEffectList(cursor);
            cursor.leave(clause, "of 'then'");
        } else {
            cursor.error(clause.open, "expected (when EXPR) then (then EFFECT ...) in rule '"
                                          + rule.name.text + "', found " + cursor.describeToken());
            cursor.skipRest(clause);
            ok = false;
        }
    }
    if (ok && (!haveWhen || !haveThen))
        cursor.error(pos, "rule '" + rule.name.text + "' needs (when EXPR) and (then EFFECT ...)");
    cursor.leave(frame, "of rule '" + rule.name.text + "'");
    if (!ok || !haveWhen || !haveThen)
        return std::nullopt;
    return rule;
}

} // namespace yalta::lang::detail
