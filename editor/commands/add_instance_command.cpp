#include "editor/commands/add_instance_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

AddInstanceCommand::AddInstanceCommand(PlanDocument *document, lang::ActionDecl action)
    : PlanCommand(document, QCoreApplication::translate("commands", "Add action instance"))
    , m_action(std::move(action)) {}

void AddInstanceCommand::redo() {
    if (!applies(!m_action.name.text.empty() && !program().findAction(m_action.name.text)))
        return;
    editDeclarations([this](lang::Program &edited) { edited.actions.push_back(m_action); });
}

void AddInstanceCommand::undo() {
    editDeclarations([](lang::Program &edited) { edited.actions.pop_back(); });
}

} // namespace yalta::editor::commands
