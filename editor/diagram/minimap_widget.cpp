#include "editor/diagram/minimap_widget.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"

#include <QGraphicsScene>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QStyleOptionGraphicsItem>
#include <algorithm>
#include <vector>

namespace yalta::editor::diagram {

namespace {

constexpr int kRenderDelayMs = 150;

} // namespace

MinimapWidget::MinimapWidget(DiagramView *view, QWidget *parent)
    : QWidget(parent)
    , m_view(view) {
    setObjectName(QStringLiteral("minimap"));
    setToolTip(tr("The whole plan: click or drag to move the view"));
    setCursor(Qt::PointingHandCursor);
    m_renderLater.setSingleShot(true);
    m_renderLater.setInterval(kRenderDelayMs);
    connect(&m_renderLater, &QTimer::timeout, this, &MinimapWidget::render);
    if (QGraphicsScene *scene = m_view->scene()) {
        connect(scene, &QGraphicsScene::changed, &m_renderLater, qOverload<>(&QTimer::start));
        connect(scene, &QGraphicsScene::sceneRectChanged, &m_renderLater,
                qOverload<>(&QTimer::start));
    }
    auto frame = [this] {
        update();
    };
    connect(m_view->horizontalScrollBar(), &QScrollBar::valueChanged, this, frame);
    connect(m_view->verticalScrollBar(), &QScrollBar::valueChanged, this, frame);
    connect(m_view, &DiagramView::zoomChanged, this, frame);
    render();
}

// Where the scene goes in the map: cheap, and done at once, so that a click maps to the
// scene as the map now stands. False when there is nothing to draw.
bool MinimapWidget::placeScene() {
    QGraphicsScene *scene = m_view->scene();
    const QRectF all = scene ? scene->sceneRect() : QRectF();
    if (all.isEmpty() || width() <= 0 || height() <= 0)
        return false;
    const double scale = std::min(width() / all.width(), height() / all.height());
    const QSizeF size = all.size() * scale;
    const QPointF origin((width() - size.width()) / 2, (height() - size.height()) / 2);
    m_sceneToMap = QTransform::fromTranslate(-all.left(), -all.top())
                   * QTransform::fromScale(scale, scale)
                   * QTransform::fromTranslate(origin.x(), origin.y());
    return true;
}

void MinimapWidget::render() {
    if (!placeScene()) {
        m_picture = QPixmap();
        update();
        return;
    }
    if (!isVisible())
        return; // drawn when shown
    QGraphicsScene *scene = m_view->scene();
    const QRectF all = scene->sceneRect();
    const QSizeF size = all.size() * std::min(width() / all.width(), height() / all.height());
    m_picture = QPixmap(size.toSize().expandedTo(QSize(1, 1)));
    m_picture.fill(Qt::white);
    QPainter painter(&m_picture);
    const QTransform toPicture = QTransform::fromTranslate(-all.left(), -all.top())
                                 * QTransform::fromScale(size.width() / all.width(),
                                                         size.height() / all.height());
    auto *diagram = qobject_cast<DiagramScene *>(scene);
    if (diagram && NodeItem::isFar(QStyleOptionGraphicsItem::levelOfDetailFromTransform(toPicture)))
        drawFar(*diagram, painter, toPicture);
    else
        scene->render(&painter, QRectF(QPointF(0, 0), size), all);
    update();
}

// What QGraphicsScene::render draws that far out, drawn straight: the background, each
// node's blocks (NodeItem::paintFar) in the items' order (parents first), then the few
// other items (links, badges) on top. The scene's own render sets up a style option and
// the painter's state for each of the 50,000 items of a large plan: some 100 ms a render.
void MinimapWidget::drawFar(DiagramScene &scene, QPainter &painter, const QTransform &toPicture) {
    painter.fillRect(QRectF(QPointF(0, 0), m_picture.size()), scene.backgroundBrush());
    painter.setTransform(toPicture);
    for (const NodeItem *item : scene.nodeItems())
        if (item->isVisible())
            item->paintFar(&painter, item->isSelected());
    // Unsorted (Qt's "no order"): sorting the 50,000 would cost more than drawing them.
    std::vector<QGraphicsItem *> others;
    for (QGraphicsItem *item : scene.items(Qt::SortOrder(-1)))
        if (item->type() != NodeItem::Type && item->isVisible())
            others.push_back(item);
    std::stable_sort(others.begin(), others.end(), [](QGraphicsItem *a, QGraphicsItem *b) {
        return a->zValue() < b->zValue();
    });
    QStyleOptionGraphicsItem option;
    for (QGraphicsItem *item : others) {
        painter.setTransform(item->sceneTransform() * toPicture);
        option.exposedRect = item->boundingRect();
        option.state = item->isSelected() ? QStyle::State_Selected : QStyle::State_None;
        item->paint(&painter, &option, nullptr);
    }
}

void MinimapWidget::paintEvent(QPaintEvent *) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::AlternateBase)); // the theme's
    if (m_picture.isNull())
        return;
    painter.drawPixmap(m_sceneToMap.map(m_view->sceneRect().topLeft()), m_picture);
    const QRectF shown =
        m_view->mapToScene(m_view->viewport()->rect()).boundingRect() & m_view->sceneRect();
    painter.setPen(QPen(QColor(0x1a, 0x73, 0xe8), 1.5));
    painter.setBrush(QColor(0x1a, 0x73, 0xe8, 40));
    painter.drawRect(m_sceneToMap.mapRect(shown));
    painter.setPen(QColor(0xaa, 0xaa, 0xaa));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(rect().adjusted(0, 0, -1, -1));
}

void MinimapWidget::resizeEvent(QResizeEvent *) {
    placeScene();
    m_renderLater.start();
}

void MinimapWidget::showEvent(QShowEvent *) {
    placeScene();
    m_renderLater.start();
}

void MinimapWidget::mousePressEvent(QMouseEvent *event) {
    centreViewAt(event->position());
}

void MinimapWidget::mouseMoveEvent(QMouseEvent *event) {
    if (event->buttons() & Qt::LeftButton)
        centreViewAt(event->position());
}

void MinimapWidget::centreViewAt(QPointF mapPoint) {
    bool invertible = false;
    const QTransform mapToScene = m_sceneToMap.inverted(&invertible);
    if (invertible)
        m_view->centerOn(mapToScene.map(mapPoint));
}

} // namespace yalta::editor::diagram
