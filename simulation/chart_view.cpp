#include "simulation/chart_view.h"

#include "simulation/chart_scene.h"

#include <QScrollBar>
#include <QWheelEvent>

namespace yalta::simulation {

namespace {

constexpr double kZoomStep = 1.25;

} // namespace

ChartView::ChartView(ChartScene *scene, QWidget *parent)
    : QGraphicsView(scene, parent)
    , m_scene(scene) {
    setObjectName(QStringLiteral("simulationChartView"));
    setAlignment(Qt::AlignLeft | Qt::AlignTop);
    setRenderHint(QPainter::Antialiasing);
    setDragMode(QGraphicsView::NoDrag);
    // The row labels stay at the left edge however far in time the chart is scrolled
    // (issue 18): the scene's label column follows the scroll bar.
    connect(horizontalScrollBar(), &QScrollBar::valueChanged, this, &ChartView::freezeLabels);
    connect(horizontalScrollBar(), &QScrollBar::rangeChanged, this, &ChartView::freezeLabels);
}

void ChartView::freezeLabels() {
    // The scene being destroyed detaches the view first, which changes the scroll range.
    if (scene() != m_scene)
        return;
    m_scene->setLabelOffset(mapToScene(0, 0).x());
}

void ChartView::resizeEvent(QResizeEvent *event) {
    QGraphicsView::resizeEvent(event);
    freezeLabels();
}

void ChartView::zoomIn() {
    zoomAt(kZoomStep, viewport()->width() / 2);
}

void ChartView::zoomOut() {
    zoomAt(1 / kZoomStep, viewport()->width() / 2);
}

void ChartView::fitTime() {
    m_scene->setPixelsPerSecond(m_scene->fittingPixelsPerSecond(viewport()->width()));
    horizontalScrollBar()->setValue(horizontalScrollBar()->minimum());
    freezeLabels();
}

void ChartView::zoomAt(double factor, int viewportX) {
    const double time = m_scene->timeAt(mapToScene(viewportX, 0).x());
    m_scene->setPixelsPerSecond(m_scene->pixelsPerSecond() * factor);
    // Put that time back under viewportX.
    const double offset = m_scene->xOf(time) - mapToScene(viewportX, 0).x();
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + static_cast<int>(offset));
    freezeLabels();
}

void ChartView::wheelEvent(QWheelEvent *event) {
    if (!(event->modifiers() & Qt::ControlModifier)) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    const int delta = event->angleDelta().y();
    if (delta != 0)
        zoomAt(delta > 0 ? kZoomStep : 1 / kZoomStep, static_cast<int>(event->position().x()));
    event->accept();
}

} // namespace yalta::simulation
