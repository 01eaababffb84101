#include "editor/commands/remove_declaration_command.h"

#include "editor/commands/declaration_table.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

RemoveDeclarationCommand::RemoveDeclarationCommand(PlanDocument *document, DeclarationRef ref)
    : PlanCommand(
        document,
        QCoreApplication::translate("commands", "Remove %1").arg(declarationKeyword(ref.kind)))
    , m_ref(std::move(ref)) {}

void RemoveDeclarationCommand::redo() {
    if (!applies(canRemove(program(), m_ref).ok()))
        return;
    m_index = *declarationIndex(program(), m_ref);
    editDeclarations([this](lang::Program &edited) { m_removed = takeDeclaration(edited, m_ref); });
}

void RemoveDeclarationCommand::undo() {
    editDeclarations([this](lang::Program &edited) {
        putDeclaration(edited, m_ref.kind, m_ref.scope, m_index, m_removed);
    });
}

} // namespace yalta::editor::commands
