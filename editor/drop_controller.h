#pragma once

#include "editor/commands/insertion_target.h"
#include "editor/diagram/insertion_points.h"
#include "util/result.h"

#include <QObject>
#include <QPoint>
#include <memory>
#include <string>
#include <vector>

class QDropEvent;
class QGraphicsView;

namespace yalta::editor {

class PaletteDock;
class PlanDocument;

namespace diagram {
class DiagramScene;
class InsertionMarksItem;
} // namespace diagram

// Drag and drop on the diagram (gui.md §2). While a palette entry or a node is dragged
// over the view, the insertion points of the layout appear on it (for a node, only
// those it can move to), the nearest one under the cursor highlighted; a drop there
// inserts the entry, or moves the node, at exactly that point as one undo step. A
// palette entry dropped away from every point goes after the node under the cursor (at
// the end of the plan on the background), as the palette's own insertion does. A plain
// drag of an instruction's box starts the move. The document, the scene, the view and
// the palette must outlive it.
class DropController : public QObject {
    Q_OBJECT

public:
    // What dragging a node carries: its stable id.
    static constexpr const char *kNodeMimeType = "application/x-yalta-node";
    // How far from a point, in view pixels, the cursor still picks it.
    static constexpr double kPickDistance = 18;

    DropController(PlanDocument *document,
                   diagram::DiagramScene *scene,
                   QGraphicsView *view,
                   PaletteDock *palette,
                   QObject *parent = nullptr);
    ~DropController() override;

    // The drop targets offered for a palette entry (movedId empty) or for moving a node.
    std::vector<diagram::InsertionPoint> targetsFor(const std::string &movedId) const;
    // The point a drop at this viewport position would use, -1 for none.
    int pickAt(QPoint viewPos) const;
    const std::vector<diagram::InsertionPoint> &shownTargets() const;
    int highlighted() const;

    // Moves a node to a target as one command; the error says why the move is refused.
    Status moveNode(const std::string &nodeId, const commands::InsertionTarget &target);

signals:
    // A refused drop, for the status bar.
    void refused(const QString &reason);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool dragOver(QDropEvent *event, bool entering);
    bool drop(QDropEvent *event);
    void dropAwayFromPoints(const QString &entry, QPoint viewPos);
    void hideTargets();
    std::string instructionAt(QPoint viewPos) const;
    void startNodeDrag();

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QGraphicsView *m_view;
    PaletteDock *m_palette;
    // In the scene only while a drag is over the view, so that the scene holds nothing
    // but the plan's items otherwise.
    std::unique_ptr<diagram::InsertionMarksItem> m_marks;
    std::string m_pressedId; // an instruction pressed, maybe dragged
    QPoint m_pressPos;
};

} // namespace yalta::editor
