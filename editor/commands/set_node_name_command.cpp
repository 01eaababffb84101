#include "editor/commands/set_node_name_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

SetNodeNameCommand::SetNodeNameCommand(PlanDocument *document, std::string nodeId, std::string name)
    : PlanCommand(document, QCoreApplication::translate("commands", "Rename"))
    , m_nodeId(std::move(nodeId))
    , m_name(std::move(name)) {}

void SetNodeNameCommand::redo() {
    const lang::Node *target = node(m_nodeId);
    const bool named =
        target
        && (target->kind == lang::NodeKind::Act || target->kind == lang::NodeKind::React
            || target->kind == lang::NodeKind::Alt || target->kind == lang::NodeKind::Par);
    if (!applies(named && !m_name.empty() && target->name.text != m_name))
        return;
    m_oldName = target->name.text;
    setName(m_name);
}

void SetNodeNameCommand::undo() {
    setName(m_oldName);
}

void SetNodeNameCommand::setName(const std::string &name) {
    editTerm(m_nodeId, [&name](lang::Node &target) { target.name.text = name; });
}

} // namespace yalta::editor::commands
