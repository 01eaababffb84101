#include "editor/plan_snippet.h"

#include "editor/large_stack_call.h"
#include "lang/parser.h"
#include "lang/printer.h"

#include <algorithm>

namespace yalta::editor {

namespace {

// A comment of the pasted text could hide the closing parentheses of the frame: the
// piece goes on lines of its own. The first diagnostic is placed in the piece's own lines.
Result<lang::Program>
parseFramed(const std::string &before, const std::string &text, const std::string &after) {
    const std::string framed = before + "\n" + text + "\n" + after;
    lang::ParseResult parsed = onLargeStack([&framed] { return lang::parse(framed); });
    if (!parsed.diagnostics.empty()) {
        const lang::Diagnostic &first = parsed.diagnostics.front();
        return Result<lang::Program>::failure(
            "line " + std::to_string(std::max(1, first.pos.line - 1)) + ", column "
            + std::to_string(first.pos.column) + ": " + first.message);
    }
    if (parsed.refused || !parsed.program.plan)
        return Result<lang::Program>::failure("the text closes the frame: check its parentheses");
    return Result<lang::Program>::success(std::move(parsed.program));
}

} // namespace

Result<std::vector<lang::Node>> readInstructions(const std::string &text) {
    using Read = Result<std::vector<lang::Node>>;
    Result<lang::Program> program = parseFramed("(plan p (params) (seq", text, "))");
    if (!program)
        return Read::failure(program.error());
    // Other forms around the plan would have parsed as declarations, not as the piece.
    const lang::Program &p = program.value();
    if (!p.classes.empty() || !p.actions.empty() || !p.syncs.empty() || !p.conditions.empty()
        || !p.events.empty() || !p.relations.empty() || !p.rules.empty() || p.header)
        return Read::failure("the text holds declarations, not only instructions");
    std::vector<lang::Node> nodes = std::move(program.value().plan->body.children);
    if (nodes.empty())
        return Read::failure("the text holds no instruction");
    return Read::success(std::move(nodes));
}

std::optional<std::vector<lang::Node>> parseInstructions(const std::string &text) {
    Result<std::vector<lang::Node>> read = readInstructions(text);
    if (!read)
        return std::nullopt;
    return std::move(read).value();
}

std::optional<lang::Expr> parseExpression(const std::string &text) {
    Result<lang::Program> program = parseFramed("(plan p (params (x", text, ")) (seq nothing))");
    if (!program || program.value().plan->params.size() != 1)
        return std::nullopt;
    return std::move(program.value().plan->params.front().value);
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
