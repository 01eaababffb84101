#include "editor/plan_snippet.h"

#include "lang/parser.h"

namespace yalta::editor {

namespace {

// A comment of the pasted text could hide the closing parentheses of the frame: the
// piece goes on lines of its own.
std::optional<lang::Program>
parseFramed(const std::string &before, const std::string &text, const std::string &after) {
    lang::ParseResult parsed = lang::parse(before + "\n" + text + "\n" + after);
    if (parsed.refused || !parsed.diagnostics.empty() || !parsed.program.plan)
        return std::nullopt;
    return std::move(parsed.program);
}

} // namespace

std::optional<std::vector<lang::Node>> parseInstructions(const std::string &text) {
    std::optional<lang::Program> program = parseFramed("(plan p (params) (seq", text, "))");
    if (!program)
        return std::nullopt;
    // Other forms around the plan would have parsed as declarations, not as the piece.
    if (!program->classes.empty() || !program->actions.empty() || !program->syncs.empty()
        || !program->conditions.empty() || !program->events.empty() || !program->relations.empty()
        || !program->rules.empty() || program->header)
        return std::nullopt;
    std::vector<lang::Node> nodes = std::move(program->plan->body.children);
    if (nodes.empty())
        return std::nullopt;
    return nodes;
}

std::optional<lang::Expr> parseExpression(const std::string &text) {
    std::optional<lang::Program> program =
        parseFramed("(plan p (params (x", text, ")) (seq nothing))");
    if (!program || program->plan->params.size() != 1)
        return std::nullopt;
    return std::move(program->plan->params.front().value);
}

} // namespace yalta::editor
