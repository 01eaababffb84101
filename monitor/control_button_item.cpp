#include "monitor/control_button_item.h"

#include <QCursor>
#include <QFontMetricsF>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>

namespace yalta::monitor {

namespace {

QFont buttonFont() {
    QFont font;
    font.setPointSizeF(8.0);
    return font;
}

} // namespace

ControlButtonItem::ControlButtonItem(const QString &name,
                                     const QString &text,
                                     const QString &tip,
                                     QGraphicsItem *parent)
    : QGraphicsObject(parent)
    , m_name(name)
    , m_text(text)
    , m_width(QFontMetricsF(buttonFont()).horizontalAdvance(text) + 12.0) {
    setObjectName(name);
    setToolTip(tip);
    setZValue(2.0);
    setCursor(Qt::PointingHandCursor);
    setAcceptedMouseButtons(Qt::LeftButton);
}

void ControlButtonItem::setEnabledLook(bool enabled) {
    setEnabled(enabled);
    update();
}

QRectF ControlButtonItem::boundingRect() const {
    return QRectF(0, 0, m_width, kHeight);
}

void ControlButtonItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor fill = !isEnabled() ? QColor(0xdd, 0xdd, 0xdd)
                        : m_pressed  ? QColor(0x1f, 0x4e, 0x9a)
                                     : QColor(0x2f, 0x6e, 0xc8);
    painter->setPen(QPen(fill.darker(130), 1.0));
    painter->setBrush(fill);
    painter->drawRoundedRect(boundingRect().adjusted(0.5, 0.5, -0.5, -0.5), 4, 4);
    painter->setPen(isEnabled() ? Qt::white : QColor(0x88, 0x88, 0x88));
    painter->setFont(buttonFont());
    painter->drawText(boundingRect(), Qt::AlignCenter, m_text);
}

void ControlButtonItem::mousePressEvent(QGraphicsSceneMouseEvent *event) {
    // Accepted, so that the release comes here and the node below is not selected.
    event->accept();
    m_pressed = true;
    update();
    emit pressed();
}

void ControlButtonItem::mouseReleaseEvent(QGraphicsSceneMouseEvent *event) {
    const bool over = boundingRect().contains(event->pos());
    m_pressed = false;
    update();
    if (over)
        emit clicked();
}

} // namespace yalta::monitor
