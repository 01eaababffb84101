#include "editor/diagram_pane.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/minimap_widget.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_view_actions.h"
#include "editor/node_search_box.h"
#include "editor/plan_document.h"

#include <QAction>
#include <QEvent>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QToolBar>
#include <QVBoxLayout>

namespace yalta::editor {

DiagramPane::DiagramPane(PlanDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_scene(new diagram::DiagramScene(this))
    , m_view(new diagram::DiagramView(m_scene, this))
    , m_search(new NodeSearchBox(document, m_scene, m_view, this))
    , m_minimap(new diagram::MinimapWidget(m_view, m_view)) {
    setObjectName(QStringLiteral("diagramPane"));
    m_viewActions = new DiagramViewActions(m_scene, m_view, this);
    QToolBar *toolBar = m_viewActions->makeToolBar(this);
    toolBar->addSeparator();
    toolBar->addWidget(m_search);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar);
    layout->addWidget(m_view);
    connect(m_document, &PlanDocument::edited, this, &DiagramPane::noteChange);
    connect(m_document, &PlanDocument::changed, this, &DiagramPane::reload);
    // The minimap sits in the view's bottom right corner, shown when the plan overflows.
    // The viewport's own resize: the view's comes before the viewport has its new size.
    m_view->viewport()->installEventFilter(this);
    connect(m_view, &diagram::DiagramView::zoomChanged, this, &DiagramPane::placeMinimap);
    connect(m_scene, &QGraphicsScene::sceneRectChanged, this, &DiagramPane::placeMinimap);
    reload();
}

void DiagramPane::noteChange(const DocumentChange &change) {
    if (!m_unshown)
        m_unshown = change;
    else if (*m_unshown != change)
        m_unshown = DocumentChange{DocumentChange::Kind::Whole, {}};
}

void DiagramPane::reload() {
    if (!m_document->syntaxOk())
        return;
    const DocumentChange change = m_unshown.value_or(DocumentChange{});
    m_unshown.reset();
    // A class body's ids ("CLASS:0.1") are not the main plan's: its edit is laid out whole.
    if (change.kind == DocumentChange::Kind::Term && !change.mayChangeDeclarations())
        m_scene->showEditedPlan(m_document->program(), change.nodeId);
    else
        m_scene->showPlan(m_document->program());
    if (m_document->filePath() != m_shownFile) {
        m_shownFile = m_document->filePath();
        m_viewActions->setExportBaseName(QFileInfo(m_shownFile).completeBaseName());
        m_view->fitToWindow(); // and again when the window is laid out
    }
}

bool DiagramPane::eventFilter(QObject *watched, QEvent *event) {
    if (watched == m_view->viewport() && event->type() == QEvent::Resize)
        placeMinimap();
    return QWidget::eventFilter(watched, event);
}

void DiagramPane::placeMinimap() {
    const QRect viewport = m_view->viewport()->geometry();
    const QSize size(std::min(200, viewport.width() / 4), std::min(150, viewport.height() / 3));
    m_minimap->setGeometry(
        QRect(viewport.bottomRight() - QPoint(size.width() + 8, size.height() + 8), size));
    const QRectF shown = m_view->mapToScene(m_view->viewport()->rect()).boundingRect();
    m_minimap->setVisible(!shown.contains(m_scene->sceneRect().adjusted(2, 2, -2, -2)));
}

int DiagramPane::search(const QString &query) {
    return m_search->search(query);
}

bool DiagramPane::exportTo(const QString &path, QString *error) {
    return m_viewActions->exportTo(path, error);
}

} // namespace yalta::editor
