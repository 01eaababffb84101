#pragma once

#include "editor/document_change.h"

#include <QDockWidget>
#include <optional>
#include <string>

class QFormLayout;
class QUndoCommand;

namespace yalta::lang {
struct Node;
}

namespace yalta::editor {

class PlanDocument;

namespace diagram {
class DiagramScene;
}

// The properties of the one node selected in the active diagram (the main plan's, or a
// composite class body's: setScene()), editable: an action's instance name, class and
// actual parameters; a react's event; an alt's number; a par's sync graph and its rules
// (add, remove); a cond's or a tq's conditions; a par's, cond's or alt's new branch, and a
// branch's place (left, right) or removal; with nothing selected in the main plan's
// diagram, the plan's name and parameters. A body's actions and sync graphs are the
// class's own (term_scope.h). Each change is one command on the document's undo stack.
// The form is rebuilt when the selection changes, and after an edit of the document that
// can change what it shows (PlanDocument::edited: the node shown, in or around it, or a
// declaration the form reads); other edits leave its widgets as they are. The document
// and the scene must outlive it.
class PropertiesDock : public QDockWidget {
    Q_OBJECT

public:
    PropertiesDock(PlanDocument *document, diagram::DiagramScene *scene, QWidget *parent = nullptr);

    // The id of the node shown; empty when none or several are selected.
    const std::string &nodeId() const { return m_nodeId; }

    // The diagram whose selection the dock shows from now on.
    void setScene(diagram::DiagramScene *scene);
    // How many times the form was made, for the tests.
    int formsBuilt() const { return m_builds; }

private:
    void follow(const DocumentChange &change); // an edit of the document
    void rebuild();
    std::string declarationsShown() const;
    void addActionRows(QFormLayout *form, const lang::Node &node);
    void addParRows(QFormLayout *form, const lang::Node &node);
    void addGuardRows(QFormLayout *form, const lang::Node &node);
    void addPlanRows(QFormLayout *form);
    void addAddBranchRow(QFormLayout *form, const lang::Node &node);
    void addBranchRows(QFormLayout *form);
    void renameAct(const std::string &nodeId, const std::string &name);
    void push(QUndoCommand *command);

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QWidget *m_form = nullptr;
    std::string m_nodeId;
    std::optional<DocumentChange> m_pendingChange; // from edited() to changed()
    bool m_showsPlan = false;                      // the plan's name and parameters
    std::string m_declarationsShown;               // declarationsShown() when the form was made
    int m_builds = 0;
};

} // namespace yalta::editor
