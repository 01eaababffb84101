#include "editor/commands/plan_command.h"

#include "editor/commands/node_path.h"
#include "editor/plan_document.h"

namespace yalta::editor::commands {

PlanCommand::PlanCommand(PlanDocument *document, const QString &text)
    : QUndoCommand(text)
    , m_document(document) {}

const lang::Program &PlanCommand::program() const {
    return m_document->program();
}

const lang::Node *PlanCommand::node(const std::string &id) const {
    return m_document->findNode(id);
}

void PlanCommand::editTerm(const std::string &nodeId,
                           const std::function<void(lang::Node &)> &edit) {
    m_document->applyEdit(
        [&](lang::Program &program) {
            lang::Node *target = findTermNode(program, nodeId);
            Q_ASSERT(target); // commands check their target before editing
            if (target)
                edit(*target);
        },
        DocumentChange{DocumentChange::Kind::Term, nodeId});
}

void PlanCommand::editDeclarations(const std::function<void(lang::Program &)> &edit) {
    m_document->applyEdit(edit, DocumentChange{DocumentChange::Kind::Declarations, {}});
}

bool PlanCommand::applies(bool valid) {
    if (!valid)
        setObsolete(true);
    return valid;
}

} // namespace yalta::editor::commands
