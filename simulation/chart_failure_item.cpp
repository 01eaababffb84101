#include "simulation/chart_failure_item.h"

#include "expr/value.h"

#include <QPainter>

namespace yalta::simulation {

ChartFailureItem::ChartFailureItem(const sim::PreFailure &failure)
    : m_failure(failure) {
    setAcceptHoverEvents(true);
    setZValue(1); // over the bars
    setToolTip(QObject::tr("%1: precondition failed at %2 s\n%3\n%4")
                   .arg(QString::fromStdString(failure.action),
                        QString::fromStdString(expr::numberText(failure.time)),
                        QString::fromStdString(failure.pre), QString::fromStdString(failure.why)));
}

void ChartFailureItem::place(double x0, double pixelsPerSecond, double y, double height) {
    prepareGeometryChange();
    m_size = height;
    setPos(x0 + m_failure.time * pixelsPerSecond, y + height / 2);
}

QRectF ChartFailureItem::boundingRect() const {
    double half = m_size / 2 + 1;
    return QRectF(-half, -half, 2 * half, 2 * half);
}

void ChartFailureItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    double half = m_size / 2 - 1;
    painter->setPen(QPen(QColor(0xd3, 0x2f, 0x2f), 2.5));
    painter->drawLine(QPointF(-half, -half), QPointF(half, half));
    painter->drawLine(QPointF(-half, half), QPointF(half, -half));
}

} // namespace yalta::simulation
