#include "simulation/chart_bar_item.h"

#include "expr/value.h"

#include <QBrush>
#include <QCursor>
#include <QPen>

namespace yalta::simulation {

namespace {

QString seconds(double t) {
    return QString::fromStdString(expr::numberText(t)) + QStringLiteral(" s");
}

} // namespace

ChartBarItem::ChartBarItem(Kind kind, QString label, double start, double end, bool ended)
    : m_kind(kind)
    , m_label(std::move(label))
    , m_start(start)
    , m_end(end)
    , m_ended(ended) {
    setAcceptHoverEvents(true);
    if (kind == Kind::Action) {
        setBrush(ended ? QColor(0x4a, 0x7d, 0xc9) : QColor(0xf0, 0x9a, 0x3e));
        QPen pen(ended ? QColor(0x2a, 0x4d, 0x89) : QColor(0xb0, 0x60, 0x10));
        if (!ended)
            pen.setStyle(Qt::DashLine);
        setPen(pen);
        setCursor(Qt::PointingHandCursor);
        setToolTip(QObject::tr("%1\nstart %2, end %3%4\nduration %5")
                       .arg(m_label, seconds(start), seconds(end),
                            ended ? QString() : QObject::tr(" (still running)"),
                            seconds(end - start)));
    } else {
        setBrush(QColor(0x5c, 0xb8, 0x5c));
        setPen(QPen(QColor(0x2e, 0x7d, 0x32)));
        setToolTip(
            QObject::tr("%1\ntrue from %2 to %3").arg(m_label, seconds(start), seconds(end)));
    }
}

void ChartBarItem::place(double x0, double pixelsPerSecond, double y, double height) {
    // A span of length 0 (a fact made by the last action) stays visible.
    double width = std::max(2.0, (m_end - m_start) * pixelsPerSecond);
    setRect(x0 + m_start * pixelsPerSecond, y, width, height);
}

} // namespace yalta::simulation
