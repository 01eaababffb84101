#pragma once

#include "editor/commands/insertion_target.h"

#include <QDockWidget>
#include <string>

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
// classes. Activating an entry (double-click, or Enter) inserts it after the selected
// instruction, or at the end of a selected seq, or at the end of the plan: a construct
// with placeholder branches (`nothing`), a class as a new instance of it (named after the
// class, numbered to be unique) and its act, in one undo step; a declared instance that
// the plan does not use yet (listed after the classes) as its act. The new node is
// selected. Entries dragged onto the diagram's insertion points go there (DropController).
// The Insert menu has a shortcut for each construct (Ctrl+Alt+P, C, A, T, R, N) and for the
// first nine classes and instances (Ctrl+Alt+1 to 9); Ctrl+Alt+I goes to the list, where
// typing a name and Enter inserts any entry.
class PaletteDock : public QDockWidget {
    Q_OBJECT

public:
    PaletteDock(PlanDocument *document, diagram::DiagramScene *scene, QWidget *parent = nullptr);

    QListWidget *list() const { return m_list; }
    // Inserts the entry with this text ("par", "cond", ..., or a class name); false when
    // there is no plan or no such entry.
    bool insert(const QString &entry);
    // Inserts the entry at a drop target; false when there is no such entry or place.
    bool insertAt(const QString &entry, const commands::InsertionTarget &target);
    // Accepts entries, and moves of nodes, dropped on this view of the diagram's scene.
    void acceptDropsOn(QGraphicsView *view);
    DropController *dropController() const { return m_dropController; }
    // Insert ▸ one action per construct, class and unused instance, with its shortcut.
    QMenu *insertMenu() const { return m_insertMenu; }

private:
    void reload();
    void reloadMenu();
    void activate(QListWidgetItem *item);

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QListWidget *m_list;
    QMenu *m_insertMenu;
    DropController *m_dropController = nullptr;
};

} // namespace yalta::editor
