#pragma once

#include <QDockWidget>
#include <string>

class QListWidget;
class QListWidgetItem;
class QGraphicsView;

namespace yalta::editor {

class PlanDocument;

namespace diagram {
class DiagramScene;
}

// The palette (gui.md §2): the constructs of the language and the document's action
// classes. Activating an entry (double-click, or Enter) inserts it after the selected
// instruction, or at the end of a selected seq, or at the end of the plan: a construct
// with placeholder branches (`nothing`), a class as a new instance of it (named after the
// class, numbered to be unique) and its act, in one undo step. The new node is selected.
// An entry dragged onto a node of the diagram is inserted there in the same way.
class PaletteDock : public QDockWidget {
    Q_OBJECT

public:
    PaletteDock(PlanDocument *document, diagram::DiagramScene *scene, QWidget *parent = nullptr);

    QListWidget *list() const { return m_list; }
    // Inserts the entry with this text ("par", "cond", ..., or a class name); false when
    // there is no plan or no such entry.
    bool insert(const QString &entry);
    // Accepts entries dropped on this view of the diagram's scene.
    void acceptDropsOn(QGraphicsView *view);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void reload();
    void activate(QListWidgetItem *item);

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QListWidget *m_list;
    QGraphicsView *m_dropView = nullptr;
};

} // namespace yalta::editor
