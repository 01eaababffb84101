#pragma once

#include <QGraphicsRectItem>
#include <QString>

namespace yalta::simulation {

// One bar of the simulation chart: an action's interval (start to end) or a span during
// which a fact holds. Its tooltip is what hovering shows: the interval and its duration,
// or the fact and its times. Clicking an action's bar is the scene's business.
class ChartBarItem : public QGraphicsRectItem {
public:
    enum class Kind { Action, Fact };

    ChartBarItem(Kind kind, QString label, double start, double end, bool ended);

    Kind kind() const { return m_kind; }
    const QString &label() const { return m_label; } // instance path, or the fact's text
    double start() const { return m_start; }
    double end() const { return m_end; }
    bool ended() const { return m_ended; }

    // Places the bar for a time scale (pixels per second), in its row at y.
    void place(double x0, double pixelsPerSecond, double y, double height);

private:
    Kind m_kind;
    QString m_label;
    double m_start;
    double m_end;
    bool m_ended;
};

} // namespace yalta::simulation
