#include "editor/diagram/arrow_head.h"

#include <QPainter>
#include <QPolygonF>
#include <cmath>

namespace yalta::editor::diagram {

void drawArrowHead(QPainter *painter, QPointF from, QPointF tip, double size) {
    const QPointF direction = tip - from;
    const double length = std::hypot(direction.x(), direction.y());
    if (length <= 0)
        return;
    const QPointF unit = direction / length;
    const QPointF normal(-unit.y(), unit.x());
    const QPointF base = tip - unit * size;
    const QPointF points[3] = {tip, base + normal * (size / 2), base - normal * (size / 2)};
    painter->drawPolygon(points, 3);
}

} // namespace yalta::editor::diagram
