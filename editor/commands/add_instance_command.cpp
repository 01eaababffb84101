#include "editor/commands/add_instance_command.h"

#include "editor/commands/term_scope.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

AddInstanceCommand::AddInstanceCommand(PlanDocument *document,
                                       lang::ActionDecl action,
                                       std::string scope)
    : PlanCommand(document, QCoreApplication::translate("commands", "Add action instance"))
    , m_action(std::move(action))
    , m_scope(std::move(scope)) {}

void AddInstanceCommand::redo() {
    if (!applies(!m_action.name.text.empty() && instancesIn(program(), m_scope)
                 && !findInstance(program(), m_scope, m_action.name.text)))
        return;
    editDeclarations(
        [this](lang::Program &edited) { instancesIn(edited, m_scope)->push_back(m_action); });
}

void AddInstanceCommand::undo() {
    editDeclarations([this](lang::Program &edited) { instancesIn(edited, m_scope)->pop_back(); });
}

} // namespace yalta::editor::commands
