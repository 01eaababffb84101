#pragma once

#include "editor/commands/insertion_target.h"
#include "editor/document_change.h"
#include "lang/plan_node.h"

#include <QDockWidget>
#include <QPointer>
#include <string>
#include <vector>

class QAction;
class QListWidget;
class QListWidgetItem;
class QGraphicsView;
class QMenu;

namespace yalta::editor {

class PlanDocument;

class DropController;

namespace diagram {
class DiagramScene;
}

// The palette (gui.md §2): the constructs of the language and the document's action
// classes. Activating an entry (double-click, or Enter) inserts it into the active diagram
// (the main plan's, or a composite class body's tab: setScene()) after the selected
// instruction, or at the end of a selected seq, or at the end of the term: a construct
// with placeholder branches (`nothing`), a class as a new instance of it (named after the
// class, numbered to be unique, declared in the term's scope: the plan, or the class as a
// local instance of its body) and its act, in one undo step; a declared instance of that
// scope that the term does not use yet (listed after the classes) as its act. The new node
// is selected. Entries dragged onto a diagram's insertion points go there (DropController).
// The Insert menu has a shortcut for each construct (Ctrl+Alt+P, C, A, T, R, N) and for the
// first nine classes and instances (Ctrl+Alt+1 to 9); Ctrl+Alt+I goes to the list, where
// typing a name and Enter inserts any entry. An edit changes only the rows and menu
// actions it alters (PlanDocument::edited): a new class is one new row, and an edit of a
// term leaves the rows as they are unless it places a declared instance or takes it out.
class PaletteDock : public QDockWidget {
    Q_OBJECT

public:
    PaletteDock(PlanDocument *document, diagram::DiagramScene *scene, QWidget *parent = nullptr);

    QListWidget *list() const { return m_list; }
    // The diagram that insert() and the list of unused instances follow.
    void setScene(diagram::DiagramScene *scene);
    diagram::DiagramScene *scene() const { return m_scene; }
    // The scope of that diagram's term (term_scope.h).
    std::string scope() const;

    // Inserts the entry with this text ("par", "cond", ..., or a class name) in the active
    // diagram, or in that scene, after the selection, or in place of a selected `nothing`;
    // false when it shows no term or there is no such entry.
    bool insert(const QString &entry);
    bool insertInto(const QString &entry, diagram::DiagramScene &scene);
    // Inserts the entry at a drop target (of the plan or of a class body: its id says) and
    // selects it in the active diagram, or in that scene; false when there is no such entry
    // or place.
    bool insertAt(const QString &entry, const commands::InsertionTarget &target);
    // With a replaced id, the `nothing` just before the target goes in the same undo step.
    bool insertAt(const QString &entry,
                  const commands::InsertionTarget &target,
                  diagram::DiagramScene &scene,
                  const std::string &replacedId = {});
    // Accepts entries, and moves of nodes, dropped on this view of a diagram's scene (the
    // active one when none is given), until the view goes.
    DropController *acceptDropsOn(QGraphicsView *view, diagram::DiagramScene *scene = nullptr);
    // The controller of the first view accepted: the main plan's.
    DropController *dropController() const;
    // Insert ▸ one action per construct, class and unused instance, with its shortcut.
    QMenu *insertMenu() const { return m_insertMenu; }

signals:
    // A drop refused by one of the views' controllers, for the status bar.
    void refused(const QString &reason);

private:
    struct Entry;
    std::vector<Entry> entries() const;
    void declareFirstCondition(lang::Node &cond);
    void follow(const DocumentChange &change); // an edit of the document
    void reload();
    void reloadMenu();
    QAction *findAction();
    void activate(QListWidgetItem *item);

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QListWidget *m_list;
    QMenu *m_insertMenu;
    std::vector<QAction *> m_entryActions; // one per row, in the menu
    QAction *m_findAction = nullptr;
    QPointer<DropController> m_dropController;
};

} // namespace yalta::editor
