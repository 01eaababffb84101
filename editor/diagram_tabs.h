#pragma once

#include <QTabWidget>

class QGraphicsView;

namespace yalta::editor {

class ClassBodyView;
class DiagramPane;
class PlanDocument;

namespace diagram {
class DiagramScene;
class DiagramView;
} // namespace diagram

// The central area's tabs: the main plan's diagram, always there, then one tab per opened
// composite class body. Double-clicking a composite action, in the plan or in a body,
// opens (or raises) its class's tab. A tab whose class is deleted, renamed or no longer
// composite closes by itself; closing a tab loses nothing, the edits being the document's.
// The current tab's diagram is the active one: the window hands it to the palette, the
// properties, the clipboard actions and the keyboard (currentDiagramChanged).
class DiagramTabs : public QTabWidget {
    Q_OBJECT

public:
    DiagramTabs(PlanDocument *document, DiagramPane *planPane, QWidget *parent = nullptr);

    // Opens or raises the tab of that class's body; null when it is no composite class
    // with a body.
    ClassBodyView *openClass(const QString &className);
    // The open tab of that class, or null.
    ClassBodyView *classTab(const QString &className) const;

    // The class of the composite action shown as that node (an id of the plan or
    // "CLASS:PATH"); empty when the node is no composite action.
    QString compositeClassOf(const std::string &nodeId) const;

    // The diagram of the current tab.
    diagram::DiagramScene *currentScene() const;
    diagram::DiagramView *currentView() const;

signals:
    // A class body's tab was made; the window gives its view the mouse tools.
    void classTabOpened(ClassBodyView *tab);
    // Another tab became current.
    void currentDiagramChanged(diagram::DiagramScene *scene, diagram::DiagramView *view);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void watch(QGraphicsView *view);
    void closeStaleTabs();

    PlanDocument *m_document;
    DiagramPane *m_planPane;
};

} // namespace yalta::editor
