#pragma once

#include "sim/simulation_result.h"

#include <QGraphicsItem>

namespace yalta::simulation {

// A red cross in an action's row where its preconditions failed; hovering tells which
// precondition and why.
class ChartFailureItem : public QGraphicsItem {
public:
    explicit ChartFailureItem(const sim::PreFailure &failure);

    const sim::PreFailure &failure() const { return m_failure; }
    // Centres the cross on the failure's time in the row at y.
    void place(double x0, double pixelsPerSecond, double y, double height);

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    sim::PreFailure m_failure;
    double m_size = 10.0;
};

} // namespace yalta::simulation
