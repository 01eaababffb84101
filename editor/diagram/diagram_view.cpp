#include "editor/diagram/diagram_view.h"

#include <QMouseEvent>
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

// The middle button pans whatever is under it; the left button selects.
void DiagramView::mousePressEvent(QMouseEvent *event) {
    if (event->button() != Qt::MiddleButton) {
        QGraphicsView::mousePressEvent(event);
        return;
    }
    setDragMode(ScrollHandDrag);
    QMouseEvent press(event->type(), event->position(), event->scenePosition(),
                      event->globalPosition(), Qt::LeftButton, Qt::LeftButton, event->modifiers());
    QGraphicsView::mousePressEvent(&press);
}

void DiagramView::mouseReleaseEvent(QMouseEvent *event) {
    if (event->button() != Qt::MiddleButton) {
        QGraphicsView::mouseReleaseEvent(event);
        return;
    }
    QMouseEvent release(event->type(), event->position(), event->scenePosition(),
                        event->globalPosition(), Qt::LeftButton, Qt::NoButton, event->modifiers());
    QGraphicsView::mouseReleaseEvent(&release);
    setDragMode(RubberBandDrag);
}

} // namespace yalta::editor::diagram
