#pragma once

#include "lang/declarations.h"

#include <QObject>
#include <QPointF>
#include <string>

class QGraphicsLineItem;
class QGraphicsView;

namespace yalta::editor {

class PlanDocument;

namespace diagram {
class DiagramScene;
}

// Draws synchronisation rules by dragging from one action to another in the diagram
// (gui.md §2): Shift+drag makes `(before A B)`, Ctrl+Shift+drag `(with A B)`. The rule
// goes into the sync graph of the innermost par whose own graph holds both actions; a
// par without one (`none`) gets a new graph, named G1, G2, ... as the first free name,
// in the same undo step. The document, the scene and the view must outlive it.
class SyncRuleTool : public QObject {
    Q_OBJECT

public:
    SyncRuleTool(PlanDocument *document,
                 diagram::DiagramScene *scene,
                 QGraphicsView *view,
                 QObject *parent = nullptr);

    // Adds the rule between two act nodes; false when no par holds both in its graph.
    bool addRule(const std::string &fromId, const std::string &toId, lang::SyncKind kind);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    std::string actionAt(QPointF viewPos) const;
    void endDrag();

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QGraphicsView *m_view;
    std::string m_from; // the act node the drag started on
    lang::SyncKind m_kind = lang::SyncKind::Before;
    QGraphicsLineItem *m_rubber = nullptr; // the line followed by the mouse while dragging
};

} // namespace yalta::editor
