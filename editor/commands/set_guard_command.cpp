#include "editor/commands/set_guard_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

SetGuardCommand::SetGuardCommand(PlanDocument *document,
                                 std::string nodeId,
                                 std::size_t index,
                                 std::string condition)
    : PlanCommand(document, QCoreApplication::translate("commands", "Set condition"))
    , m_nodeId(std::move(nodeId))
    , m_index(index)
    , m_condition(std::move(condition)) {}

void SetGuardCommand::redo() {
    const lang::Node *target = node(m_nodeId);
    const bool guarded =
        target && (target->kind == lang::NodeKind::Cond || target->kind == lang::NodeKind::Tq)
        && m_index < target->guards.size();
    if (!applies(guarded && !m_condition.empty()
                 && target->guards[m_index].condition.text != m_condition))
        return;
    m_oldCondition = target->guards[m_index].condition.text;
    setCondition(m_condition);
}

void SetGuardCommand::undo() {
    setCondition(m_oldCondition);
}

void SetGuardCommand::setCondition(const std::string &condition) {
    editTerm(m_nodeId, [this, &condition](lang::Node &target) {
        target.guards[m_index].condition.text = condition;
    });
}

} // namespace yalta::editor::commands
