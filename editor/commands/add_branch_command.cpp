#include "editor/commands/add_branch_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

AddBranchCommand::AddBranchCommand(PlanDocument *document,
                                   std::string choiceId,
                                   std::size_t index,
                                   lang::Node branch,
                                   std::optional<lang::Guard> guard)
    : PlanCommand(document, QCoreApplication::translate("commands", "Add branch"))
    , m_choiceId(std::move(choiceId))
    , m_index(index)
    , m_branch(branch.kind == lang::NodeKind::Seq ? std::move(branch)
                                                  : lang::Node::seq({std::move(branch)}))
    , m_guard(std::move(guard)) {}

void AddBranchCommand::redo() {
    const lang::Node *choice = node(m_choiceId);
    const bool branching =
        choice
        && (choice->kind == lang::NodeKind::Par || choice->kind == lang::NodeKind::Alt
            || choice->kind == lang::NodeKind::Cond);
    const bool guarded = choice && choice->kind == lang::NodeKind::Cond;
    if (!applies(branching && m_index <= choice->children.size() && guarded == m_guard.has_value()))
        return;
    editTerm(m_choiceId, [this](lang::Node &target) {
        target.children.insert(target.children.begin() + static_cast<std::ptrdiff_t>(m_index),
                               m_branch);
        if (m_guard)
            target.guards.insert(target.guards.begin() + static_cast<std::ptrdiff_t>(m_index),
                                 *m_guard);
    });
}

void AddBranchCommand::undo() {
    editTerm(m_choiceId, [this](lang::Node &target) {
        target.children.erase(target.children.begin() + static_cast<std::ptrdiff_t>(m_index));
        if (m_guard)
            target.guards.erase(target.guards.begin() + static_cast<std::ptrdiff_t>(m_index));
    });
}

} // namespace yalta::editor::commands
