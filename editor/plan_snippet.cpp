#include "editor/plan_snippet.h"

#include "lang/parser.h"
#include "lang/printer.h"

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

// The language's printer writes expressions only inside forms: print a one-binding
// instance and take the binding's value out of it.
std::string printExpression(const lang::Expr &expr) {
    lang::Program program;
    lang::ActionDecl action;
    action.name.text = "x";
    action.className.text = "c";
    action.actuals.push_back(lang::Binding{lang::Name{"p", {}}, expr});
    program.actions.push_back(std::move(action));
    const std::string printed = lang::print(program);
    const std::size_t start = printed.find("(p ");
    const std::size_t end = printed.rfind(')', printed.rfind(')') - 1);
    if (start == std::string::npos || end == std::string::npos || end <= start + 3)
        return {};
    // A long expression is printed over several lines; strings hold no raw line breaks,
    // so each break and its indent can become one space.
    std::string oneLine;
    const std::string value = printed.substr(start + 3, end - start - 3);
    for (std::size_t i = 0; i < value.size(); ++i) {
        if (value[i] != '\n') {
            oneLine += value[i];
            continue;
        }
        while (i + 1 < value.size() && value[i + 1] == ' ')
            ++i;
        oneLine += ' ';
    }
    return oneLine;
}

} // namespace yalta::editor
