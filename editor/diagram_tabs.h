#pragma once

#include <QTabWidget>

class QGraphicsView;

namespace yalta::editor {

class ClassBodyView;
class DiagramPane;
class PlanDocument;

// The central area's tabs: the main plan's diagram, always there, then one tab per opened
// composite class body. Double-clicking a composite action, in the plan or in a body,
// opens (or raises) its class's tab. A tab whose class is deleted, renamed or no longer
// composite closes by itself; closing a tab loses nothing, the edits being the document's.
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

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void watch(QGraphicsView *view);
    void closeStaleTabs();

    PlanDocument *m_document;
};

} // namespace yalta::editor
