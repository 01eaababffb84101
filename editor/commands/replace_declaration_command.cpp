#include "editor/commands/replace_declaration_command.h"

#include "editor/commands/declaration_comments.h"
#include "editor/commands/declaration_table.h"
#include "lang/printer.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

ReplaceDeclarationCommand::ReplaceDeclarationCommand(PlanDocument *document,
                                                     DeclarationRef ref,
                                                     lang::Program fragment)
    : PlanCommand(
        document,
        QCoreApplication::translate("commands", "Edit %1").arg(declarationKeyword(ref.kind)))
    , m_ref(std::move(ref))
    , m_new(std::move(fragment)) {}

void ReplaceDeclarationCommand::redo() {
    const std::optional<std::size_t> index = declarationIndex(program(), m_ref);
    if (!applies(index && fragmentName(m_new, m_ref.kind) == m_ref.name))
        return;
    m_index = *index;
    m_old = copyDeclaration(program(), m_ref);
    // A text typed without comments changes the declaration, not what is said about it;
    // comments typed with it replace the old ones.
    if (!carriesComments(m_new, m_ref.kind))
        copyComments(m_old, m_new, m_ref.kind);
    // An edit that writes the same text is no edit: keep it off the undo stack.
    if (!applies(lang::print(m_old) != lang::print(m_new)))
        return;
    put(m_new);
}

void ReplaceDeclarationCommand::undo() {
    put(m_old);
}

void ReplaceDeclarationCommand::put(const lang::Program &fragment) {
    editDeclarations([&](lang::Program &edited) {
        takeDeclaration(edited, m_ref);
        putDeclaration(edited, m_ref.kind, m_ref.scope, m_index, fragment);
    });
}

} // namespace yalta::editor::commands
