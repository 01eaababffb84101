#pragma once

#include <QPointF>

class QPainter;

namespace yalta::editor::diagram {

// A filled arrow head at tip, pointing away from `from`, in the painter's brush.
void drawArrowHead(QPainter *painter, QPointF from, QPointF tip, double size = 7.0);

} // namespace yalta::editor::diagram
