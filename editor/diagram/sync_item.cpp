#include "editor/diagram/sync_item.h"

#include "editor/diagram/arrow_head.h"
#include "editor/diagram/diagram_style.h"

#include <QGraphicsScene>
#include <QPainter>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <QStyleOptionGraphicsItem>
#include <algorithm>
#include <cmath>

namespace yalta::editor::diagram {

namespace {

constexpr double kFarOut = 0.2;  // below this scale rules are not drawn
constexpr double kWithGap = 2.0; // half the distance between the two lines of `with`

} // namespace

SyncItem::SyncItem(SyncLink link, const DiagramStyle &style)
    : m_link(std::move(link))
    , m_style(style) {
    describe();
}

void SyncItem::setLink(SyncLink link) {
    if (link == m_link)
        return;
    prepareGeometryChange();
    m_link = std::move(link);
    describe();
    update();
}

void SyncItem::describe() {
    setZValue(1e6); // above every node
}

QString SyncItem::toolTipText() const {
    const bool with = m_link.kind == lang::SyncKind::With;
    return QStringLiteral("%1: (%2 %3 %4)")
        .arg(QString::fromStdString(m_link.syncName),
             with ? QStringLiteral("with") : QStringLiteral("before"),
             QString::fromStdString(m_link.fromId), QString::fromStdString(m_link.toId));
}

QPainterPath SyncItem::path() const {
    QPainterPath path(m_link.from);
    path.cubicTo(m_link.control1(), m_link.control2(), m_link.to);
    return path;
}

// Only the line itself: a long link's bounding rect covers boxes it passes by.
QPainterPath SyncItem::shape() const {
    QPainterPathStroker stroker;
    stroker.setWidth(8);
    return stroker.createStroke(path());
}

QRectF SyncItem::boundingRect() const {
    // A cubic curve lies inside the hull of its control points.
    const QPointF points[4] = {m_link.from, m_link.control1(), m_link.control2(), m_link.to};
    double left = points[0].x(), right = left, top = points[0].y(), bottom = top;
    for (const QPointF &p : points) {
        left = std::min(left, p.x());
        right = std::max(right, p.x());
        top = std::min(top, p.y());
        bottom = std::max(bottom, p.y());
    }
    return QRectF(QPointF(left, top), QPointF(right, bottom)).adjusted(-8, -8, 8, 8);
}

void SyncItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    const double lod =
        QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    if (lod < kFarOut)
        return;
    const bool with = m_link.kind == lang::SyncKind::With;
    const QColor ink = m_style.syncInk(with);
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setBrush(Qt::NoBrush);
    const QPainterPath path = this->path();
    if (with) {
        // A double line: a wide dashed stroke hollowed out by a narrow one in the
        // background colour, which follows a curve as well as a straight line.
        QPen outer(ink, 2 * kWithGap + 1.4, Qt::DashLine, Qt::FlatCap);
        outer.setDashPattern({3.0, 1.5});
        painter->setPen(outer);
        painter->drawPath(path);
        QPen inner(scene() ? scene()->backgroundBrush().color() : Qt::white, 2 * kWithGap - 1.4);
        inner.setCapStyle(Qt::FlatCap);
        painter->setPen(inner);
        painter->drawPath(path);
        return;
    }
    painter->setPen(QPen(ink, 1.4, Qt::DashLine));
    painter->drawPath(path);
    painter->setPen(QPen(ink, 1.0));
    painter->setBrush(ink);
    drawArrowHead(painter, m_link.control2(), m_link.to, 9.0);
}

} // namespace yalta::editor::diagram
