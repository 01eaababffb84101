#pragma once

#include <QObject>
#include <string>
#include <vector>

class QAction;

namespace yalta::editor {

class PlanDocument;

namespace diagram {
class DiagramScene;
}

// Cut, copy, paste and delete on the nodes selected in the active diagram (the main plan's,
// or a composite class body's: setScene()). Subtrees travel as
// plan text (lang::printNode) on the system clipboard, so that they can be pasted into a
// text editor and back. Every change is one undoable command (a macro when it takes
// several); the selection follows what was pasted. Both the document and the scene must
// outlive it.
class EditActions : public QObject {
    Q_OBJECT

public:
    EditActions(PlanDocument *document, diagram::DiagramScene *scene, QObject *parent = nullptr);

    QAction *cutAction() const { return m_cut; }
    QAction *copyAction() const { return m_copy; }
    QAction *pasteAction() const { return m_paste; }
    QAction *deleteAction() const { return m_delete; }

    // The diagram the actions follow from now on; it must outlive them or be replaced.
    void setScene(diagram::DiagramScene *scene);

    // The selected nodes whose ancestors are not selected, in preorder: what copy and
    // delete act on. The root seq is never among them.
    std::vector<std::string> selectedSubtrees() const;

    void copy();
    void cut();
    // Inserts the clipboard's instructions after the selected instruction (at the end of a
    // selected seq; at the end of the term when nothing is selected). False when the
    // clipboard holds no plan text.
    bool paste();
    void deleteSelection();

signals:
    // Why the clipboard's text was not pasted (the first diagnostic), for the status bar.
    void refused(const QString &reason);

private:
    void updateEnabled();

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QAction *m_cut;
    QAction *m_copy;
    QAction *m_paste;
    QAction *m_delete;
};

} // namespace yalta::editor
