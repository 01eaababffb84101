#include "monitor/breakpoint_mark_item.h"

#include "editor/diagram/node_item.h"

#include <QPainter>

namespace yalta::monitor {

BreakpointMarkItem::BreakpointMarkItem(QGraphicsItem *node)
    : QGraphicsItem(node) {
    // Node items lay out in scene coordinates: the corner of the box, not of the item.
    if (auto *item = qgraphicsitem_cast<editor::diagram::NodeItem *>(node))
        setPos(item->box().rect.topLeft());
    setZValue(1.0);
    setToolTip(QObject::tr("Breakpoint: the run pauses when this node starts or traps"));
}

QRectF BreakpointMarkItem::boundingRect() const {
    return QRectF(-kRadius - 1, -kRadius - 1, 2 * kRadius + 2, 2 * kRadius + 2);
}

void BreakpointMarkItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(Qt::white, 1.5));
    painter->setBrush(QColor(0xd0, 0x20, 0x20));
    painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
}

} // namespace yalta::monitor
