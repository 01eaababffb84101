#include "lang/parser.h"

#include "lang/parse_parts.h"
#include "lang/token_cursor.h"

#include <limits>
#include <string>

namespace yalta::lang {

namespace {

using detail::parseBinding;
using detail::parseBranch;
using detail::parseEffectList;
using detail::parseExpr;
using detail::parseRuleBody;

std::string lineOf(SourcePos pos) {
    return "line " + std::to_string(pos.line);
}

// Reads the top-level forms of language.md §2 into a Program.
class ProgramParser {
public:
    ProgramParser(std::string_view text, Diagnostics &diagnostics)
        : m_cursor(text, diagnostics) {
        // Action instances are most of a large plan's declarations: counting them first
        // (a scan at memory speed) sizes their list once, instead of copying megabytes
        // through its reallocations.
        std::size_t instances = 0;
        for (std::size_t at = text.find("(action"); at != std::string_view::npos;
             at = text.find("(action", at + 7))
            ++instances;
        m_program.actions.reserve(instances);
    }

    Program run();
    bool refused() const { return m_cursor.aborted(); }

private:
    void topLevelForm();
    bool dispatch(std::string_view head,
                  const TokenCursor::Frame &frame,
                  SourcePos pos,
                  Comments comments);
    void header(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    void relation(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    void event(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    void condition(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    std::optional<ActionDecl> action(const TokenCursor::Frame &frame, SourcePos pos);
    std::optional<SyncDecl> sync(const TokenCursor::Frame &frame, SourcePos pos);
    void classDecl(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    void classClause(ClassDecl &decl);
    void plan(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    void checkpoint(const TokenCursor::Frame &frame, SourcePos pos, Comments comments);
    std::optional<SExpr> sexpr();
    std::optional<Node> planBody(std::string_view owner);

    TokenCursor m_cursor;
    Program m_program;
    SourcePos m_firstPlan;
};

Program ProgramParser::run() {
    while (m_cursor.kind() != TokenKind::End) {
        if (m_cursor.kind() == TokenKind::Open) {
            topLevelForm();
        } else if (m_cursor.kind() == TokenKind::Close) {
            m_cursor.error(m_cursor.token().pos, "unbalanced parentheses: unexpected ')'");
            m_cursor.advance();
        } else {
            m_cursor.unexpected("a top-level form '(...)'");
            m_cursor.advance();
        }
    }
    m_program.trailing = m_cursor.takeAllComments();
    return std::move(m_program);
}

void ProgramParser::topLevelForm() {
    SourcePos pos = m_cursor.token().pos;
    Comments comments = m_cursor.takeCommentsBefore(pos);
    TokenCursor::Frame frame = m_cursor.enter();
    if (m_cursor.kind() != TokenKind::Symbol) {
        m_cursor.unexpected("a form name (class, action, plan, ...)");
        m_cursor.skipRest(frame);
        return;
    }
    // A view of the source, which outlives the parse.
    const std::string_view head = m_cursor.token().text;
    SourcePos headPos = m_cursor.token().pos;
    m_cursor.advance();
    if (!dispatch(head, frame, pos, std::move(comments))) {
        m_cursor.error(headPos, "unknown form '" + std::string(head)
                                    + "' (expected yalta, relation, event, condition, class, "
                                      "action, sync, rule, plan or checkpoint)");
        m_cursor.skipRest(frame);
    }
}

// Reads the form named head, the cursor past it; false if head names no top-level form.
bool ProgramParser::dispatch(std::string_view head,
                             const TokenCursor::Frame &frame,
                             SourcePos pos,
                             Comments comments) {
    if (head == "yalta") {
        header(frame, pos, std::move(comments));
    } else if (head == "relation") {
        relation(frame, pos, std::move(comments));
    } else if (head == "event") {
        event(frame, pos, std::move(comments));
    } else if (head == "condition") {
        condition(frame, pos, std::move(comments));
    } else if (head == "class") {
        classDecl(frame, pos, std::move(comments));
    } else if (head == "action") {
        if (std::optional<ActionDecl> decl = action(frame, pos)) {
            decl->comments = std::move(comments);
            m_program.actions.push_back(std::move(*decl));
        }
    } else if (head == "sync") {
        if (std::optional<SyncDecl> decl = sync(frame, pos)) {
            decl->comments = std::move(comments);
            m_program.syncs.push_back(std::move(*decl));
        }
    } else if (head == "rule") {
        if (std::optional<Rule> rule = parseRuleBody(m_cursor, frame, pos)) {
            rule->comments = std::move(comments);
            m_program.rules.push_back(std::move(*rule));
        }
    } else if (head == "plan") {
        plan(frame, pos, std::move(comments));
    } else if (head == "checkpoint") {
        checkpoint(frame, pos, std::move(comments));
    } else {
        return false;
    }
    return true;
}

// (yalta VERSION)
void ProgramParser::header(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    std::optional<long long> version = m_cursor.integer("the language version", 1, 1);
    if (!version) {
        m_cursor.skipRest(frame);
        return;
    }
    if (m_program.header) {
        m_cursor.error(pos, "duplicate header (yalta ...) (first at "
                                + lineOf(m_program.header->pos) + ")");
    } else {
        m_program.header = Header{static_cast<int>(*version), pos, std::move(comments)};
    }
    m_cursor.leave(frame, "of 'yalta' (it takes one version number)");
}

// (relation NAME ARITY)
void ProgramParser::relation(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    std::optional<Name> name = m_cursor.name("a relation name");
    if (!name) {
        m_cursor.skipRest(frame);
        return;
    }
    if (m_cursor.atListEnd()) {
        m_cursor.error(m_cursor.token().pos,
                       "'relation' takes NAME and ARITY: arity of '" + name->text + "' is missing");
        m_cursor.skipRest(frame);
        return;
    }
    std::optional<long long> arity = m_cursor.integer("the arity of '" + name->text + "'", 0, 64);
    if (!arity) {
        // Kept with an unknown arity, so that its uses are not reported as unknown too.
        m_program.relations.push_back(RelationDecl{std::move(*name), -1, pos, std::move(comments)});
        m_cursor.skipRest(frame);
        return;
    }
    m_program.relations.push_back(
        RelationDecl{std::move(*name), static_cast<int>(*arity), pos, std::move(comments)});
    m_cursor.leave(frame, "of 'relation' (it takes NAME and ARITY)");
}

// (event NAME ["description"])
void ProgramParser::event(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    std::optional<Name> name = m_cursor.name("an event name");
    if (!name) {
        m_cursor.skipRest(frame);
        return;
    }
    EventDecl decl{std::move(*name), {}, pos, std::move(comments)};
    if (m_cursor.kind() == TokenKind::String) {
        decl.description = m_cursor.token().value;
        m_cursor.advance();
    } else if (!m_cursor.atListEnd()) {
        m_cursor.unexpected("a description string for event '" + decl.name.text + "'");
        m_program.events.push_back(std::move(decl));
        m_cursor.skipRest(frame);
        return;
    }
    m_program.events.push_back(std::move(decl));
    m_cursor.leave(frame, "of 'event' (it takes NAME and a description)");
}

// (condition NAME EXPR)
void ProgramParser::condition(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    std::optional<Name> name = m_cursor.name("a condition name");
    if (!name) {
        m_cursor.skipRest(frame);
        return;
    }
    if (name->text == "T") {
        m_cursor.error(name->pos, "'T' is the always-true condition and cannot be declared");
        m_cursor.skipRest(frame);
        return;
    }
    if (m_cursor.atListEnd()) {
        m_cursor.error(m_cursor.token().pos, "condition '" + name->text + "' has no expression");
        m_cursor.skipRest(frame);
        return;
    }
    std::optional<Expr> expr = parseExpr(m_cursor);
    if (!expr) {
        // Kept (always true in place of the broken expression), so that its uses are not
        // reported as unknown; a file with syntax errors is never printed or run.
        Expr placeholder;
        placeholder.kind = ExprKind::Boolean;
        placeholder.boolean = true;
        m_program.conditions.push_back(
            ConditionDecl{std::move(*name), std::move(placeholder), pos, std::move(comments)});
        m_cursor.skipRest(frame);
        return;
    }
    m_program.conditions.push_back(
        ConditionDecl{std::move(*name), std::move(*expr), pos, std::move(comments)});
    m_cursor.leave(frame, "of condition (it takes NAME and one expression)");
}

// (action NAME CLASS (P EXPR) ...)
std::optional<ActionDecl> ProgramParser::action(const TokenCursor::Frame &frame, SourcePos pos) {
    ActionDecl decl;
    decl.pos = pos;
    std::optional<Name> name = m_cursor.name("an action name");
    if (!name) {
        m_cursor.skipRest(frame);
        return std::nullopt;
    }
    decl.name = std::move(*name);
    if (m_cursor.atListEnd()) {
        m_cursor.error(m_cursor.token().pos,
                       "action '" + decl.name.text + "' has no class (action NAME CLASS ...)");
        m_cursor.skipRest(frame);
        return std::nullopt;
    }
    std::optional<Name> className = m_cursor.name("a class name");
    if (!className) {
        m_cursor.skipRest(frame);
        return decl; // kept without a class, so that its uses are not reported as unknown
    }
    decl.className = std::move(*className);
    while (!m_cursor.atListEnd()) {
        if (std::optional<Binding> actual = parseBinding(m_cursor, "an actual parameter"))
            decl.actuals.push_back(std::move(*actual));
    }
    m_cursor.leave(frame, "of action '" + decl.name.text + "'");
    return decl;
}

// (sync NAME (before A B) (with A B) ...)
std::optional<SyncDecl> ProgramParser::sync(const TokenCursor::Frame &frame, SourcePos pos) {
    SyncDecl decl;
    decl.pos = pos;
    std::optional<Name> name = m_cursor.name("a sync graph name");
    if (!name) {
        m_cursor.skipRest(frame);
        return std::nullopt;
    }
    if (name->text == "none") {
        m_cursor.error(name->pos, "'none' means a par without rules and cannot be declared");
        m_cursor.skipRest(frame);
        return std::nullopt;
    }
    decl.name = std::move(*name);
    while (!m_cursor.atListEnd()) {
        if (m_cursor.kind() != TokenKind::Open) {
            m_cursor.unexpected("(before A B) or (with A B)");
            m_cursor.skipItem();
            continue;
        }
        SyncRule rule;
        rule.pos = m_cursor.token().pos;
        TokenCursor::Frame ruleFrame = m_cursor.enter();
        if (m_cursor.isSymbol("before") || m_cursor.isSymbol("with")) {
            rule.kind = m_cursor.isSymbol("before") ? SyncKind::Before : SyncKind::With;
        } else {
            m_cursor.unexpected("'before' or 'with'");
            m_cursor.skipRest(ruleFrame);
            continue;
        }
        std::string keyword = rule.kind == SyncKind::Before ? "before" : "with";
        m_cursor.advance();
        std::optional<Name> first =
            m_cursor.atListEnd() ? std::nullopt : m_cursor.name("an action name");
        std::optional<Name> second =
            !first || m_cursor.atListEnd() ? std::nullopt : m_cursor.name("an action name");
        if (!first || !second) {
            if (m_cursor.atListEnd())
                m_cursor.error(rule.pos, "'" + keyword + "' takes two action names");
            m_cursor.skipRest(ruleFrame);
            continue;
        }
        rule.first = std::move(*first);
        rule.second = std::move(*second);
        m_cursor.leave(ruleFrame, "of '" + keyword + "' (it takes two action names)");
        decl.rules.push_back(std::move(rule));
    }
    m_cursor.leave(frame, "of sync '" + decl.name.text + "'");
    return decl;
}

// (class NAME CLAUSE ...)
void ProgramParser::classDecl(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    ClassDecl decl;
    decl.pos = pos;
    decl.comments = std::move(comments);
    std::optional<Name> name = m_cursor.name("a class name");
    if (!name) {
        m_cursor.skipRest(frame);
        return;
    }
    decl.name = std::move(*name);
    while (!m_cursor.atListEnd())
        classClause(decl);
    if (m_cursor.kind() == TokenKind::Close)
        decl.trailing = m_cursor.takeCommentsBefore(m_cursor.token().pos);
    m_cursor.leave(frame, "of class '" + decl.name.text + "'");
    if (!decl.kind)
        m_cursor.error(decl.name.pos, "class '" + decl.name.text + "' has no (kind ...)");
    m_program.classes.push_back(std::move(decl));
}

void ProgramParser::classClause(ClassDecl &decl) {
    SourcePos pos = m_cursor.token().pos;
    if (m_cursor.kind() != TokenKind::Open) {
        m_cursor.unexpected("a clause (kind ...), (params ...), ... of class '" + decl.name.text
                            + "'");
        m_cursor.skipItem();
        return;
    }
    Comments comments = m_cursor.takeCommentsBefore(pos);
    TokenCursor::Frame frame = m_cursor.enter();
    if (m_cursor.kind() != TokenKind::Symbol) {
        m_cursor.unexpected("a clause name");
        m_cursor.skipRest(frame);
        return;
    }
    std::string head(m_cursor.token().text);
    SourcePos headPos = m_cursor.token().pos;
    m_cursor.advance();
    if (head == "rule") {
        if (std::optional<Rule> rule = parseRuleBody(m_cursor, frame, pos)) {
            rule->comments = std::move(comments);
            decl.rules.push_back(std::move(*rule));
        }
        return;
    }
    if (head == "action") {
        if (std::optional<ActionDecl> local = action(frame, pos)) {
            local->comments = std::move(comments);
            decl.actions.push_back(std::move(*local));
        }
        return;
    }
    if (head == "sync") {
        if (std::optional<SyncDecl> local = sync(frame, pos)) {
            local->comments = std::move(comments);
            decl.syncs.push_back(std::move(*local));
        }
        return;
    }
    if (head == "yalta" || head == "relation" || head == "event" || head == "condition"
        || head == "class" || head == "plan" || head == "checkpoint") {
        // A top-level form inside a class: the class lacks its ')'. Say so, read the form
        // as what it is, and do not report the end of the file as unclosed again.
        m_cursor.error(pos, "class '" + decl.name.text + "' is not closed: expected ')' before ("
                                + head + " ...) (to close '(' at " + lineOf(decl.pos) + ")");
        m_cursor.suppressEndReport();
        dispatch(head, frame, pos, std::move(comments));
        return;
    }
    ClassClause clause = ClassClause::Count;
    for (int c = 0; c < static_cast<int>(ClassClause::Count); ++c)
        if (head == clauseKeyword(static_cast<ClassClause>(c)))
            clause = static_cast<ClassClause>(c);
    if (clause == ClassClause::Count) {
        m_cursor.error(headPos, "unknown clause '" + head + "' in class '" + decl.name.text
                                    + "' (expected kind, params, duration, mode, primitive, pre, "
                                      "rule, effects, action, sync or body)");
        m_cursor.skipRest(frame);
        return;
    }
    int index = static_cast<int>(clause);
    if (decl.clausePos[index].known()) {
        m_cursor.error(pos, "duplicate clause '" + head + "' in class '" + decl.name.text
                                + "' (first at " + lineOf(decl.clausePos[index]) + ")");
        m_cursor.skipRest(frame);
        return;
    }
    decl.clausePos[index] = pos;
    decl.clauseComments[index] = std::move(comments);
    std::string context = "of '" + head + "' in class '" + decl.name.text + "'";
    switch (clause) {
    case ClassClause::Kind: {
        std::string_view word = m_cursor.kind() == TokenKind::Symbol ? m_cursor.token().text : "";
        if (word == "atomic")
            decl.kind = ClassKind::Atomic;
        else if (word == "continuous")
            decl.kind = ClassKind::Continuous;
        else if (word == "composite")
            decl.kind = ClassKind::Composite;
        else {
            m_cursor.unexpected("atomic, continuous or composite");
            m_cursor.skipRest(frame);
            // A bad kind is reported once here, not again as a missing kind.
            decl.kind = ClassKind::Atomic;
            decl.clausePos[index] = {};
            return;
        }
        m_cursor.advance();
        break;
    }
    case ClassClause::Params:
        while (!m_cursor.atListEnd()) {
            std::optional<Name> param = m_cursor.name("a parameter name");
            if (!param)
                continue;
            if (param->text == "true" || param->text == "false" || param->text == "inf")
                m_cursor.error(param->pos, "'" + param->text + "' cannot name a parameter");
            else
                decl.params.push_back(std::move(*param));
        }
        break;
    case ClassClause::Duration: {
        Duration duration;
        bool ok = true;
        for (double *bound : {&duration.min, &duration.max}) {
            if (m_cursor.kind() == TokenKind::Number) {
                ok = ok && !m_cursor.token().malformed; // reported by the lexer
                *bound = m_cursor.token().number;
                m_cursor.advance();
            } else if (bound == &duration.max && m_cursor.isSymbol("inf")) {
                *bound = std::numeric_limits<double>::infinity();
                m_cursor.advance();
            } else {
                m_cursor.unexpected(bound == &duration.min ? "a minimum duration in seconds"
                                                           : "a maximum duration (seconds or inf)");
                ok = false;
                break;
            }
        }
        if (!ok && !m_cursor.atListEnd()) {
            m_cursor.skipRest(frame);
            decl.clausePos[index] = {};
            return;
        }
        if (ok && (duration.min < 0 || duration.min > duration.max))
            m_cursor.error(pos, "duration of class '" + decl.name.text + "' needs 0 <= MIN <= MAX");
        decl.duration = duration;
        break;
    }
    case ClassClause::Mode: {
        std::string_view word = m_cursor.kind() == TokenKind::Symbol ? m_cursor.token().text : "";
        if (word == "auto")
            decl.mode = Mode::Auto;
        else if (word == "semi")
            decl.mode = Mode::Semi;
        else if (word == "manual")
            decl.mode = Mode::Manual;
        else {
            m_cursor.unexpected("auto, semi or manual");
            m_cursor.skipRest(frame);
            return;
        }
        m_cursor.advance();
        break;
    }
    case ClassClause::Primitive: {
        std::optional<Name> name = m_cursor.name("a robot primitive name");
        if (!name) {
            m_cursor.skipRest(frame);
            return;
        }
        Primitive primitive{std::move(*name), {}};
        while (!m_cursor.atListEnd()) {
            if (std::optional<Binding> arg = parseBinding(m_cursor, "a primitive argument"))
                primitive.args.push_back(std::move(*arg));
        }
        decl.primitive = std::move(primitive);
        break;
    }
    case ClassClause::Pre:
        while (!m_cursor.atListEnd()) {
            if (std::optional<Expr> pre = parseExpr(m_cursor))
                decl.pre.push_back(std::move(*pre));
        }
        break;
    case ClassClause::Effects:
        decl.effects = parseEffectList(m_cursor);
        break;
    case ClassClause::Body: {
        std::optional<Node> body = planBody("class '" + decl.name.text + "'");
        if (!body) {
            m_cursor.skipRest(frame);
            return;
        }
        decl.body = std::move(*body);
        break;
    }
    case ClassClause::Count:
        break;
    }
    m_cursor.leave(frame, context);
}

std::optional<Node> ProgramParser::planBody(std::string_view owner) {
    if (m_cursor.atListEnd()) {
        m_cursor.unexpected("the plan term (seq ...) of " + std::string(owner));
        return std::nullopt;
    }
    std::optional<Node> body = parseBranch(m_cursor);
    if (body && !m_cursor.atListEnd()) {
        m_cursor.unexpected("')': " + std::string(owner) + " has one plan term");
        return std::nullopt;
    }
    return body;
}

// (plan NAME [(params (P EXPR) ...)] S)
void ProgramParser::plan(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    std::optional<Name> name = m_cursor.name("a plan name");
    if (!name) {
        m_cursor.skipRest(frame);
        return;
    }
    if (m_firstPlan.known()) {
        m_cursor.error(pos, "second plan '" + name->text
                                + "' (a file holds one plan; the first is at " + lineOf(m_firstPlan)
                                + ")");
        m_cursor.skipRest(frame);
        return;
    }
    m_firstPlan = pos;
    PlanDecl decl;
    decl.name = std::move(*name);
    decl.pos = pos;
    decl.comments = std::move(comments);
    std::optional<Node> body;
    if (m_cursor.kind() == TokenKind::Open) {
        // (params ...) is optional: a list with another head is already the plan term.
        SourcePos listPos = m_cursor.token().pos;
        Comments listComments = m_cursor.takeCommentsBefore(listPos);
        TokenCursor::Frame listFrame = m_cursor.enter();
        std::string head = m_cursor.kind() == TokenKind::Symbol ? std::string(m_cursor.token().text)
                                                                : std::string();
        if (head == "params") {
            decl.paramsPos = listPos;
            decl.comments.insert(decl.comments.end(), listComments.begin(), listComments.end());
            m_cursor.advance();
            while (!m_cursor.atListEnd()) {
                if (std::optional<Binding> param = parseBinding(m_cursor, "a plan parameter"))
                    decl.params.push_back(std::move(*param));
            }
            m_cursor.leave(listFrame, "of 'params'");
        } else if (detail::isInstructionKeyword(head)) {
            m_cursor.advance();
            body = detail::parseInstructionBody(m_cursor, listFrame, head, listPos,
                                                std::move(listComments));
            if (body && body->kind != NodeKind::Seq) {
                Node seq = Node::seq();
                seq.pos = body->pos;
                seq.children.push_back(std::move(*body));
                body = std::move(seq);
            }
        } else {
            m_cursor.error(listPos, "expected (params (P EXPR) ...) or the plan term after the "
                                    "plan name, found "
                                        + m_cursor.describeToken());
            m_cursor.skipRest(listFrame);
        }
    }
    if (!body)
        body = planBody("plan '" + decl.name.text + "'");
    if (body)
        decl.body = std::move(*body);
    else
        decl.body = Node::seq({});
    if (m_cursor.kind() == TokenKind::Close)
        decl.trailing = m_cursor.takeCommentsBefore(m_cursor.token().pos);
    m_cursor.leave(frame, "of plan '" + decl.name.text + "'");
    m_program.plan = std::move(decl);
}

// (checkpoint ITEM ...): carried as generic S-expressions (semantics.md §8).
void ProgramParser::checkpoint(const TokenCursor::Frame &frame, SourcePos pos, Comments comments) {
    Checkpoint result;
    result.pos = pos;
    result.comments = std::move(comments);
    while (!m_cursor.atListEnd()) {
        if (std::optional<SExpr> item = sexpr())
            result.items.push_back(std::move(*item));
    }
    m_cursor.leave(frame, "of 'checkpoint'");
    if (m_program.checkpoint)
        m_cursor.error(pos,
                       "duplicate checkpoint (first at " + lineOf(m_program.checkpoint->pos) + ")");
    else
        m_program.checkpoint = std::move(result);
}

std::optional<SExpr> ProgramParser::sexpr() {
    const Token &token = m_cursor.token();
    SExpr item;
    item.pos = token.pos;
    switch (token.kind) {
    case TokenKind::Symbol:
        item.kind = SExpr::Kind::Symbol;
        item.text = std::string(token.text);
        break;
    case TokenKind::DataRef:
        item.kind = SExpr::Kind::DataRef;
        item.text = std::string(token.text);
        break;
    case TokenKind::String:
        item.kind = SExpr::Kind::String;
        item.text = token.value;
        break;
    case TokenKind::Number:
        item.kind = SExpr::Kind::Number;
        item.number = token.number;
        break;
    case TokenKind::Open: {
        TokenCursor::Frame frame = m_cursor.enter();
        while (!m_cursor.atListEnd()) {
            if (std::optional<SExpr> inner = sexpr())
                item.items.push_back(std::move(*inner));
        }
        m_cursor.leave(frame, "");
        return item;
    }
    default:
        return std::nullopt;
    }
    m_cursor.advance();
    return item;
}

} // namespace

ParseResult parse(std::string_view text) {
    ParseResult result;
    ProgramParser parser(text, result.diagnostics);
    result.program = parser.run();
    result.refused = parser.refused();
    // A checkpoint's nested seqs mark running composites (language.md §3): kept there.
    if (!result.program.isCheckpoint()) {
        if (result.program.plan)
            detail::flattenSeqs(result.program.plan->body);
        for (ClassDecl &decl : result.program.classes)
            if (decl.body)
                detail::flattenSeqs(*decl.body);
    }
    if (result.program.plan)
        assignIds(result.program.plan->body);
    for (ClassDecl &decl : result.program.classes)
        if (decl.body)
            assignIds(*decl.body);
    sortByPlace(result.diagnostics);
    return result;
}

} // namespace yalta::lang
