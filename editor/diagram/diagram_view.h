#pragma once

#include <QGraphicsView>

namespace yalta::editor::diagram {

// A view on a diagram scene: Ctrl+wheel zooms about the cursor, a plain wheel scrolls,
// dragging with the middle button pans (over boxes too: the scene never sees it), and fitToWindow()
// shows the whole plan. Zoom is kept between kMinZoom and kMaxZoom so that a huge plan can still be
// seen whole. After fitToWindow() the view keeps fitting as it is resized, until the user zooms.
class DiagramView : public QGraphicsView {
    Q_OBJECT

public:
    static constexpr double kMinZoom = 0.005;
    static constexpr double kMaxZoom = 4.0;

    explicit DiagramView(QGraphicsScene *scene, QWidget *parent = nullptr);

    double zoom() const;
    void setZoom(double zoom);
    void zoomBy(double factor);
    void fitToWindow();
    bool fitsToWindow() const { return m_keepFitting; }

signals:
    void zoomChanged(double zoom);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void applyZoom(double zoom);
    void fit();

    bool m_keepFitting = false;
    bool m_panning = false; // the middle button is down
    QPoint m_panFrom;
};

} // namespace yalta::editor::diagram
