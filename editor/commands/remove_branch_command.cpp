#include "editor/commands/remove_branch_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

RemoveBranchCommand::RemoveBranchCommand(PlanDocument *document,
                                         std::string choiceId,
                                         std::size_t index)
    : PlanCommand(document, QCoreApplication::translate("commands", "Remove branch"))
    , m_choiceId(std::move(choiceId))
    , m_index(index) {}

void RemoveBranchCommand::redo() {
    const lang::Node *choice = node(m_choiceId);
    const bool branching =
        choice
        && (choice->kind == lang::NodeKind::Par || choice->kind == lang::NodeKind::Alt
            || choice->kind == lang::NodeKind::Cond);
    if (!applies(branching && choice->children.size() > 1 && m_index < choice->children.size()))
        return;
    editTerm(m_choiceId, [this](lang::Node &target) {
        const auto at = target.children.begin() + static_cast<std::ptrdiff_t>(m_index);
        m_branch = std::move(*at);
        target.children.erase(at);
        if (m_index < target.guards.size()) {
            const auto guard = target.guards.begin() + static_cast<std::ptrdiff_t>(m_index);
            m_guard = std::move(*guard);
            target.guards.erase(guard);
        }
    });
}

void RemoveBranchCommand::undo() {
    editTerm(m_choiceId, [this](lang::Node &target) {
        target.children.insert(target.children.begin() + static_cast<std::ptrdiff_t>(m_index),
                               std::move(*m_branch));
        if (m_guard)
            target.guards.insert(target.guards.begin() + static_cast<std::ptrdiff_t>(m_index),
                                 std::move(*m_guard));
        m_branch.reset();
        m_guard.reset();
    });
}

} // namespace yalta::editor::commands
