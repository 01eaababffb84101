#include "editor/commands/rename_declaration_command.h"

#include "editor/commands/declaration_table.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

RenameDeclarationCommand::RenameDeclarationCommand(PlanDocument *document,
                                                   DeclarationRef ref,
                                                   std::string name)
    : PlanCommand(
        document,
        QCoreApplication::translate("commands", "Rename %1").arg(declarationKeyword(ref.kind)))
    , m_ref(std::move(ref))
    , m_name(std::move(name)) {}

void RenameDeclarationCommand::redo() {
    if (!applies(canRename(program(), m_ref, m_name).ok()))
        return;
    editDeclarations([this](lang::Program &edited) { renameDeclaration(edited, m_ref, m_name); });
}

void RenameDeclarationCommand::undo() {
    DeclarationRef renamed = m_ref;
    renamed.name = m_name;
    editDeclarations(
        [&](lang::Program &edited) { renameDeclaration(edited, renamed, m_ref.name); });
}

} // namespace yalta::editor::commands
