#pragma once

#include "editor/diagram/insertion_points.h"

#include <QGraphicsItem>
#include <vector>

namespace yalta::editor::diagram {

// The drop targets shown over the diagram while something is dragged: a small mark on
// each insertion point (a bar across a seq arrow, a slot on a fork), the one under the
// cursor highlighted. One item for all of them, above the nodes, so that a drag over a
// large plan adds one item, not thousands.
class InsertionMarksItem : public QGraphicsItem {
public:
    enum { Type = UserType + 3 };

    InsertionMarksItem();

    void setPoints(std::vector<InsertionPoint> points);
    const std::vector<InsertionPoint> &points() const { return m_points; }
    // The highlighted point, -1 for none.
    void setHighlighted(int index);
    int highlighted() const { return m_highlighted; }

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    QRectF markRect(const InsertionPoint &point, bool highlighted) const;

    std::vector<InsertionPoint> m_points;
    int m_highlighted = -1;
    QRectF m_bounds;
};

} // namespace yalta::editor::diagram
