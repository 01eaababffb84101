#include "editor/declaration_text.h"

#include "editor/commands/declaration_comments.h"
#include "editor/commands/declaration_table.h"
#include "editor/large_stack_call.h"
#include "lang/parser.h"
#include "lang/printer.h"

namespace yalta::editor {

namespace {

std::size_t formCount(const lang::Program &program) {
    return program.relations.size() + program.events.size() + program.conditions.size()
           + program.classes.size() + program.actions.size() + program.syncs.size()
           + program.rules.size() + (program.plan ? 1 : 0) + (program.header ? 1 : 0)
           + (program.checkpoint ? 1 : 0);
}

} // namespace

Result<lang::Program> parseDeclaration(commands::DeclarationKind kind, const std::string &text) {
    lang::ParseResult parsed = onLargeStack([&text] { return lang::parse(text); });
    if (parsed.refused || !parsed.diagnostics.empty()) {
        const lang::Diagnostic &first = parsed.diagnostics.front();
        return Result<lang::Program>::failure(std::to_string(first.pos.line) + ":"
                                              + std::to_string(first.pos.column) + ": "
                                              + first.message);
    }
    const std::string keyword = commands::declarationKeyword(kind);
    if (formCount(parsed.program) != 1 || commands::fragmentName(parsed.program, kind).empty())
        return Result<lang::Program>::failure("write one (" + keyword + " ...) form");
    commands::attachTrailingComments(parsed.program, kind);
    return Result<lang::Program>::success(std::move(parsed.program));
}

std::string declarationText(const lang::Program &program,
                            const commands::DeclarationRef &ref,
                            bool withComments) {
    return fragmentText(commands::copyDeclaration(program, ref), ref.kind, withComments);
}

std::string fragmentText(lang::Program fragment, commands::DeclarationKind kind, bool withComments) {
    if (!withComments)
        commands::dropComments(fragment, kind);
    std::string text = lang::print(fragment);
    while (!text.empty() && text.back() == '\n')
        text.pop_back();
    return text;
}

lang::Program newClassFragment(const std::string &name, lang::ClassKind kind) {
    lang::ClassDecl cls;
    cls.name.text = name;
    cls.kind = kind;
    if (kind == lang::ClassKind::Composite)
        cls.body = lang::Node::seq({lang::Node{}});
    lang::Program fragment;
    fragment.classes.push_back(std::move(cls));
    return fragment;
}

} // namespace yalta::editor
