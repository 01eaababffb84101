#include "editor/commands/add_declaration_command.h"

#include "editor/commands/declaration_table.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

AddDeclarationCommand::AddDeclarationCommand(PlanDocument *document,
                                             DeclarationKind kind,
                                             std::string scope,
                                             lang::Program fragment)
    : PlanCommand(document,
                  QCoreApplication::translate("commands", "Add %1").arg(declarationKeyword(kind)))
    , m_ref{kind, std::move(scope), fragmentName(fragment, kind)}
    , m_fragment(std::move(fragment)) {}

void AddDeclarationCommand::redo() {
    if (!applies(canAdd(program(), m_ref.kind, m_ref.scope, m_ref.name).ok()))
        return;
    m_index = declarationNames(program(), m_ref.kind, m_ref.scope).size();
    editDeclarations([this](lang::Program &edited) {
        putDeclaration(edited, m_ref.kind, m_ref.scope, m_index, m_fragment);
    });
}

void AddDeclarationCommand::undo() {
    editDeclarations([this](lang::Program &edited) { takeDeclaration(edited, m_ref); });
}

} // namespace yalta::editor::commands
