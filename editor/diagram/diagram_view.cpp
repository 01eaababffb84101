#include "editor/diagram/diagram_view.h"

#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace yalta::editor::diagram {

DiagramView::DiagramView(QGraphicsScene *scene, QWidget *parent)
    : QGraphicsView(scene, parent) {
    setObjectName(QStringLiteral("diagramView"));
    setRenderHint(QPainter::Antialiasing);
    setRenderHint(QPainter::TextAntialiasing);
    setTransformationAnchor(AnchorUnderMouse);
    setResizeAnchor(AnchorViewCenter);
    setDragMode(RubberBandDrag);
    // Items paint their own level of detail; a full update is cheaper than tracking
    // thousands of small dirty regions.
    setViewportUpdateMode(SmartViewportUpdate);
    setOptimizationFlag(DontSavePainterState);
    setToolTip(tr("Plan diagram: Ctrl+wheel to zoom, drag with the middle button to pan"));
}

double DiagramView::zoom() const {
    return transform().m11();
}

void DiagramView::setZoom(double zoom) {
    m_keepFitting = false;
    applyZoom(zoom);
}

void DiagramView::applyZoom(double zoom) {
    const double clamped = std::clamp(zoom, kMinZoom, kMaxZoom);
    setTransform(QTransform::fromScale(clamped, clamped));
    emit zoomChanged(clamped);
}

void DiagramView::zoomBy(double factor) {
    setZoom(zoom() * factor);
}

void DiagramView::fitToWindow() {
    m_keepFitting = true;
    fit();
}

void DiagramView::fit() {
    if (!scene())
        return;
    const QRectF all = scene()->sceneRect();
    fitInView(all, Qt::KeepAspectRatio);
    // A small plan is shown at its natural size, not blown up; a huge one no smaller
    // than the least zoom.
    if (zoom() > 1.0 || zoom() < kMinZoom)
        applyZoom(std::clamp(zoom(), kMinZoom, 1.0));
    else
        emit zoomChanged(zoom());
    centerOn(all.center());
}

void DiagramView::resizeEvent(QResizeEvent *event) {
    QGraphicsView::resizeEvent(event);
    if (m_keepFitting)
        fit();
}

void DiagramView::wheelEvent(QWheelEvent *event) {
    if (!(event->modifiers() & Qt::ControlModifier)) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    // One notch (120 eighths of a degree) zooms by 15 %, touchpads in smaller steps.
    zoomBy(std::pow(1.15, event->angleDelta().y() / 120.0));
    event->accept();
}

// The middle button pans whatever is under it, boxes included (issue 18): the view
// scrolls itself and the scene never sees the button; the left button selects.
void DiagramView::mousePressEvent(QMouseEvent *event) {
    if (event->button() != Qt::MiddleButton) {
        QGraphicsView::mousePressEvent(event);
        return;
    }
    m_panning = true;
    m_panFrom = event->position().toPoint();
    viewport()->setCursor(Qt::ClosedHandCursor);
    event->accept();
}

void DiagramView::mouseMoveEvent(QMouseEvent *event) {
    if (!m_panning) {
        QGraphicsView::mouseMoveEvent(event);
        return;
    }
    const QPoint at = event->position().toPoint();
    const QPoint delta = at - m_panFrom;
    m_panFrom = at;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
    event->accept();
}

void DiagramView::mouseReleaseEvent(QMouseEvent *event) {
    if (event->button() != Qt::MiddleButton || !m_panning) {
        QGraphicsView::mouseReleaseEvent(event);
        return;
    }
    m_panning = false;
    viewport()->unsetCursor();
    event->accept();
}

} // namespace yalta::editor::diagram
