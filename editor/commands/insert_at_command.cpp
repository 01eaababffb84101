#include "editor/commands/insert_at_command.h"

#include "editor/commands/term_insertion.h"
#include "editor/commands/term_scope.h"

#include <QCoreApplication>

namespace yalta::editor::commands {

InsertAtCommand::InsertAtCommand(PlanDocument *document,
                                 InsertionTarget target,
                                 std::vector<lang::Node> instructions)
    : PlanCommand(document, QCoreApplication::translate("commands", "Insert"))
    , m_target(std::move(target))
    , m_instructions(std::move(instructions)) {}

void InsertAtCommand::redo() {
    const AddressedTerm term(program(), scopeOf(m_target.containerId));
    if (!applies(term.root() && targetExists(*term.root(), m_target)))
        return;
    m_before = *node(m_target.containerId);
    const lang::Guard guard = newBranchGuard(program());
    editTerm(m_target.containerId, [this, &guard](lang::Node &container) {
        insertAt(container, m_target, m_instructions, guard);
    });
}

void InsertAtCommand::undo() {
    editTerm(m_target.containerId, [this](lang::Node &container) { container = *m_before; });
}

} // namespace yalta::editor::commands
