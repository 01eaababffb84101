#pragma once

#include <QGraphicsView>

namespace yalta::simulation {

class ChartScene;

// Shows a ChartScene. Zoom is in time only: Ctrl+wheel, zoomIn() and zoomOut() change
// the scene's pixels per second and keep the time under the cursor (or the view's centre)
// in place; fitTime() fits the whole run in the view's width. The scene's label column
// is kept at the view's left edge.
class ChartView : public QGraphicsView {
    Q_OBJECT

public:
    explicit ChartView(ChartScene *scene, QWidget *parent = nullptr);

    ChartScene *chartScene() const { return m_scene; }
    void zoomIn();
    void zoomOut();
    void fitTime();

protected:
    void wheelEvent(QWheelEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    // Puts the scene's label column at the viewport's left edge.
    void freezeLabels();
    // Scales time by factor, keeping the time at viewport x where it is.
    void zoomAt(double factor, int viewportX);

    ChartScene *m_scene;
};

} // namespace yalta::simulation
