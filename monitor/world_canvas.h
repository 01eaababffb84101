#pragma once

#include "expr/value.h"

#include <QRectF>
#include <QTimer>
#include <QWidget>
#include <optional>
#include <string>
#include <vector>

namespace yalta::monitor {

class RunSession;

// The workcell drawn from the knowledge base and the simulated world (gui.md §3): from
// above (x-y) and from the side (x-z), side by side in a wide widget, one above the other
// in a tall one, both at one scale that fits every body and reach. Effectors are discs
// with their reach (a dashed circle about their base) and, when the KB gives them one,
// their `safety` distance (a red circle about them); other bodies with a position are
// squares; a line joins an effector to what it holds; names label them, and a body's
// tooltip gives its position for reading and exactly (issue 18). The world moves
// every tick (50 ms of simulated time): changes only mark the canvas, which repaints at
// most every kRepaintMs of wall time.
class WorldCanvas : public QWidget {
    Q_OBJECT

public:
    static constexpr int kRepaintMs = 40;

    struct Body {
        std::string name;
        expr::Vec3 position;
        bool effector = false;
        std::string holding;            // effectors: the object held, "" if none
        std::optional<expr::Vec3> base; // effectors: where the reach is measured from
        double reach = 0.0;             // effectors, m
        double safety = 0.0;            // the KB's `safety` attribute, m; 0 for none
    };

    explicit WorldCanvas(RunSession *session, QWidget *parent = nullptr);

    // What the canvas draws, read from the session now, by name.
    std::vector<Body> bodies() const;
    // Where a point of the workcell is drawn in each view, in widget coordinates, and the
    // rectangles of the two views.
    QPointF topPoint(const expr::Vec3 &p) const;
    QPointF sidePoint(const expr::Vec3 &p) const;
    QRectF topRect() const { return m_top; }
    QRectF sideRect() const { return m_side; }
    // Lays the views out for the bodies as they are now (paintEvent does it too).
    void layoutViews();

    // A body's mark in a view (its disc or square), and the labels of a view as drawn:
    // inside the view, clear of every mark and of each other when there is room.
    struct Label {
        QString text;
        QRectF box;
    };
    QRectF markRect(const Body &body, bool top) const;
    std::vector<Label> labels(const std::vector<Body> &bodies, bool top) const;
    // The tooltip over a widget point: the body drawn there, its position (and reach,
    // safety) for reading, and the exact values (issue 18); the canvas's own tip elsewhere.
    QString toolTipAt(const QPointF &point) const;

    QSize sizeHint() const override { return {480, 260}; }

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void paintView(QPainter &painter,
                   const std::vector<Body> &bodies,
                   bool top,
                   const QRectF &rect) const;
    QPointF project(const expr::Vec3 &p, bool top) const;

    RunSession *m_session;
    QTimer m_repaint;
    // The model's extent (m) and the scale (px/m) every view shares.
    double m_minX = 0, m_maxX = 1, m_minY = 0, m_maxY = 1, m_minZ = 0, m_maxZ = 1;
    double m_scale = 100.0;
    QRectF m_top;
    QRectF m_side;
};

} // namespace yalta::monitor
