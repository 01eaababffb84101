#pragma once

#include <QPixmap>
#include <QTimer>
#include <QTransform>
#include <QWidget>

namespace yalta::editor::diagram {

class DiagramScene;
class DiagramView;

// The minimap of a large plan (gui.md §1): the whole scene in small, with the part the
// view shows framed; a click or a drag there centres the view on that point. The scene
// is drawn once into a pixmap and again only a moment after it changes or the map is
// resized or shown, so that scrolling costs a rectangle, not a repaint of thousands of
// items, and a hidden map (a plan that fits) or one resized many times while a window is
// laid out costs nothing.
class MinimapWidget : public QWidget {
    Q_OBJECT

public:
    explicit MinimapWidget(DiagramView *view, QWidget *parent = nullptr);

    // Scene to minimap coordinates, as last drawn.
    const QTransform &sceneToMap() const { return m_sceneToMap; }

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;

private:
    bool placeScene();
    void render();
    void drawFar(DiagramScene &scene, QPainter &painter, const QTransform &toPicture);
    void centreViewAt(QPointF mapPoint);

    DiagramView *m_view;
    QPixmap m_picture;
    QTransform m_sceneToMap;
    QTimer m_renderLater;
};

} // namespace yalta::editor::diagram
