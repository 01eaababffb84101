#pragma once

#include "lang/program.h"

#include <QUndoCommand>
#include <functional>
#include <string>

namespace yalta::editor {
class PlanDocument;
}

namespace yalta::editor::commands {

// The base of every edit of a PlanDocument: one user action, undoable. Commands hold
// node ids and values (the subtrees and declarations they remove, the old value of what
// they set), never pointers into the program, which is re-read after every edit. A
// command whose target does not exist when it is pushed does nothing and marks itself
// obsolete, so that QUndoStack drops it.
class PlanCommand : public QUndoCommand {
protected:
    PlanCommand(PlanDocument *document, const QString &text);

    PlanDocument *document() const { return m_document; }
    const lang::Program &program() const;
    // The node with this id, of the main plan or of a class body ("CLASS:PATH"), or null.
    const lang::Node *node(const std::string &id) const;

    // Changes the subtree at nodeId, of the main plan or of a class body.
    void editTerm(const std::string &nodeId, const std::function<void(lang::Node &)> &edit);
    // Changes declarations only.
    void editDeclarations(const std::function<void(lang::Program &)> &edit);

    // For redo(): when the command cannot apply, it marks itself obsolete; returns valid.
    bool applies(bool valid);

private:
    PlanDocument *m_document;
};

} // namespace yalta::editor::commands
