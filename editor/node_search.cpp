#include "editor/node_search.h"

#include "editor/commands/term_scope.h"
#include "editor/plan_snippet.h"

#include <algorithm>
#include <cctype>

namespace yalta::editor {

namespace {

bool contains(std::string_view text, std::string_view query) {
    return std::search(text.begin(), text.end(), query.begin(), query.end(),
                       [](char a, char b) {
                           return std::tolower(static_cast<unsigned char>(a))
                                  == std::tolower(static_cast<unsigned char>(b));
                       })
           != text.end();
}

bool matches(const lang::Program &program,
             const std::string &scope,
             const lang::Node &node,
             std::string_view query) {
    if (node.kind == lang::NodeKind::React)
        return contains(node.name.text, query);
    if (node.kind != lang::NodeKind::Act)
        return false;
    if (contains(node.name.text, query))
        return true;
    const lang::ActionDecl *action = commands::findInstance(program, scope, node.name.text);
    if (!action)
        return false;
    if (contains(action->className.text, query))
        return true;
    return std::any_of(action->actuals.begin(), action->actuals.end(),
                       [&](const lang::Binding &actual) {
                           return contains(printExpression(actual.value), query);
                       });
}

void collect(const lang::Program &program,
             const std::string &scope,
             const lang::Node &node,
             std::string_view query,
             std::vector<std::string> &found) {
    if (matches(program, scope, node, query))
        found.push_back(node.id);
    for (const lang::Node &child : node.children)
        collect(program, scope, child, query, found);
}

} // namespace

std::vector<std::string>
findNodes(const lang::Program &program, std::string_view query, const std::string &scope) {
    std::vector<std::string> found;
    const commands::AddressedTerm term(program, scope);
    if (!query.empty() && term.root())
        collect(program, scope, *term.root(), query, found);
    return found;
}

} // namespace yalta::editor
