#include "editor/diagram/insertion_marks_item.h"

#include <QPainter>

namespace yalta::editor::diagram {

namespace {

const QColor kMark(0x1a, 0x73, 0xe8);

} // namespace

InsertionMarksItem::InsertionMarksItem() {
    setZValue(3e6); // above nodes, sync links and the sync tool's rubber line
    setAcceptedMouseButtons(Qt::NoButton);
}

void InsertionMarksItem::setPoints(std::vector<InsertionPoint> points) {
    prepareGeometryChange();
    m_points = std::move(points);
    m_highlighted = -1;
    m_bounds = QRectF();
    for (const InsertionPoint &point : m_points)
        m_bounds |= markRect(point, true);
    update();
}

void InsertionMarksItem::setHighlighted(int index) {
    if (index == m_highlighted)
        return;
    m_highlighted = index;
    update();
}

// A seq's points cross its arrow horizontally; a branch slot stands upright, as a
// branch would.
QRectF InsertionMarksItem::markRect(const InsertionPoint &point, bool highlighted) const {
    const double grow = highlighted ? 1.6 : 1.0;
    const bool slot = point.target.kind == commands::InsertionTarget::Kind::Branch;
    const QSizeF size = slot ? QSizeF(8 * grow, 22 * grow) : QSizeF(22 * grow, 8 * grow);
    return QRectF(point.at - QPointF(size.width() / 2, size.height() / 2), size);
}

QRectF InsertionMarksItem::boundingRect() const {
    return m_bounds.adjusted(-2, -2, 2, 2);
}

void InsertionMarksItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    painter->setRenderHint(QPainter::Antialiasing);
    for (std::size_t i = 0; i < m_points.size(); ++i) {
        const bool lit = static_cast<int>(i) == m_highlighted;
        QColor fill = kMark;
        fill.setAlpha(lit ? 255 : 70);
        painter->setPen(QPen(kMark, lit ? 2 : 1));
        painter->setBrush(fill);
        painter->drawRoundedRect(markRect(m_points[i], lit), 3, 3);
    }
}

} // namespace yalta::editor::diagram
