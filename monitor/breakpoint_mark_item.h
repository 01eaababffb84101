#pragma once

#include <QGraphicsItem>

namespace yalta::monitor {

// The mark of a breakpoint on a node: a red disc on its box's top-left corner, a child of
// the node's item so that it moves and goes with it.
class BreakpointMarkItem : public QGraphicsItem {
public:
    static constexpr double kRadius = 6.0;

    explicit BreakpointMarkItem(QGraphicsItem *node);

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;
};

} // namespace yalta::monitor
