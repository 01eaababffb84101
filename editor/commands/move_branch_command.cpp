#include "editor/commands/move_branch_command.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

namespace {

template<class T>
void moveElement(std::vector<T> &items, std::size_t from, std::size_t to) {
    T item = std::move(items[from]);
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(from));
    items.insert(items.begin() + static_cast<std::ptrdiff_t>(to), std::move(item));
}

} // namespace

MoveBranchCommand::MoveBranchCommand(PlanDocument *document,
                                     std::string choiceId,
                                     std::size_t from,
                                     std::size_t to)
    : PlanCommand(document, QCoreApplication::translate("commands", "Move branch"))
    , m_choiceId(std::move(choiceId))
    , m_from(from)
    , m_to(to) {}

void MoveBranchCommand::redo() {
    const lang::Node *choice = node(m_choiceId);
    const bool branching =
        choice
        && (choice->kind == lang::NodeKind::Par || choice->kind == lang::NodeKind::Alt
            || choice->kind == lang::NodeKind::Cond);
    if (!applies(branching && m_from != m_to && m_from < choice->children.size()
                 && m_to < choice->children.size()))
        return;
    move(m_from, m_to);
}

void MoveBranchCommand::undo() {
    move(m_to, m_from);
}

void MoveBranchCommand::move(std::size_t from, std::size_t to) {
    editTerm(m_choiceId, [from, to](lang::Node &target) {
        moveElement(target.children, from, to);
        if (target.kind == lang::NodeKind::Cond)
            moveElement(target.guards, from, to);
    });
}

} // namespace yalta::editor::commands
