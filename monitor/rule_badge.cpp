#include "monitor/rule_badge.h"

#include <QCoreApplication>
#include <QPainter>

namespace yalta::monitor {

namespace {

constexpr double kWidth = 34.0;
constexpr double kHeight = 16.0;

QString tr(const char *text) {
    return QCoreApplication::translate("yalta::monitor::RuleBadge", text);
}

} // namespace

RuleBadge::RuleBadge(QStringList rules, QGraphicsItem *node)
    : QGraphicsItem(node)
    , m_rules(std::move(rules)) {
    const QRectF box = node->boundingRect();
    setPos(box.right() - kWidth + 4, box.top() - kHeight / 2);
    setZValue(2); // over the node's own paint and its neighbours' edges
    updateToolTip();
}

void RuleBadge::fire(const QString &rule, double time) {
    if (!m_fired.contains(rule))
        m_fired << rule;
    m_firedAt << tr("%1 fired at %2 s").arg(rule, QString::number(time, 'g', 6));
    updateToolTip();
    update();
}

void RuleBadge::updateToolTip() {
    QString tip = tr("Active rules:");
    for (const QString &r : m_rules)
        tip += QLatin1Char('\n') + r;
    for (const QString &f : m_firedAt)
        tip += QLatin1Char('\n') + f;
    setToolTip(tip);
}

QRectF RuleBadge::boundingRect() const {
    return {0, 0, kWidth, kHeight};
}

void RuleBadge::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) {
    const bool fired = !m_fired.isEmpty();
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(fired ? QColor(150, 0, 20) : QColor(60, 60, 110), 1));
    painter->setBrush(fired ? QColor(220, 40, 50) : QColor(235, 235, 250));
    painter->drawRoundedRect(boundingRect(), kHeight / 2, kHeight / 2);
    painter->setPen(fired ? Qt::white : QColor(40, 40, 90));
    QFont font = painter->font();
    font.setPointSizeF(7.5);
    font.setBold(fired);
    painter->setFont(font);
    painter->drawText(boundingRect(), Qt::AlignCenter,
                      (fired ? QStringLiteral("! ") : QStringLiteral("R "))
                          + QString::number(count()));
}

} // namespace yalta::monitor
