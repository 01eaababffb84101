#include "editor/commands/plan_command.h"

#include "editor/commands/node_path.h"
#include "editor/commands/term_scope.h"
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
            const std::string scope = splitAddress(nodeId).className;
            lang::ClassDecl *owner = nullptr;
            for (lang::ClassDecl &cls : program.classes)
                if (!scope.empty() && cls.name.text == scope && cls.body)
                    owner = &cls;
            // A body is numbered from "CLASS:0" while it is edited, so that the edit reads
            // the same ids as the command holds (the ids of its diagram); from "0" again after.
            if (owner)
                lang::assignIds(*owner->body, rootIdOf(scope));
            lang::Node *target =
                owner ? findNode(*owner->body, nodeId) : findTermNode(program, nodeId);
            Q_ASSERT(target); // commands check their target before editing
            if (target)
                edit(*target);
            if (owner)
                lang::assignIds(*owner->body);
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
