#include "editor/diagnostic_badge_item.h"

#include <QPainter>

namespace yalta::editor {

namespace {

constexpr double kRadius = 8;

} // namespace

DiagnosticBadgeItem::DiagnosticBadgeItem(std::string nodeId, bool error, const QString &messages)
    : m_nodeId(std::move(nodeId))
    , m_error(error) {
    setToolTip(messages);
    setZValue(10000); // above every node item, however deep
    setAcceptHoverEvents(false);
}

void DiagnosticBadgeItem::placeOn(const QRectF &box) {
    setPos(box.right() - kRadius / 2, box.top() + kRadius / 2);
}

QRectF DiagnosticBadgeItem::boundingRect() const {
    return QRectF(-kRadius - 1, -kRadius - 1, 2 * kRadius + 2, 2 * kRadius + 2);
}

void DiagnosticBadgeItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(Qt::white, 1.5));
    painter->setBrush(m_error ? QColor(0xd0, 0x24, 0x24) : QColor(0xe0, 0x98, 0x00));
    painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
    QFont font = painter->font();
    font.setBold(true);
    font.setPixelSize(12);
    painter->setFont(font);
    painter->setPen(Qt::white);
    painter->drawText(QRectF(-kRadius, -kRadius, 2 * kRadius, 2 * kRadius), Qt::AlignCenter,
                      QStringLiteral("!"));
}

} // namespace yalta::editor
