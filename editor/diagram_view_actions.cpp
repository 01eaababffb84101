#include "editor/diagram_view_actions.h"

#include "editor/diagram/diagram_export.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QToolBar>

namespace yalta::editor {

DiagramViewActions::DiagramViewActions(diagram::DiagramScene *scene,
                                       diagram::DiagramView *view,
                                       QWidget *owner)
    : QObject(owner)
    , m_scene(scene)
    , m_view(view)
    , m_owner(owner)
    , m_fit(new QAction(tr("&Fit to Window"), this))
    , m_zoomIn(new QAction(tr("Zoom &In"), this))
    , m_zoomOut(new QAction(tr("Zoom &Out"), this))
    , m_export(new QAction(tr("&Export Diagram…"), this)) {
    m_fit->setObjectName(QStringLiteral("fitAction"));
    m_fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    m_fit->setToolTip(tr("Show the whole diagram (Ctrl+0)"));
    m_zoomIn->setObjectName(QStringLiteral("zoomInAction"));
    m_zoomIn->setShortcuts(QKeySequence::ZoomIn);
    m_zoomIn->setToolTip(tr("Zoom in (Ctrl+wheel up)"));
    m_zoomOut->setObjectName(QStringLiteral("zoomOutAction"));
    m_zoomOut->setShortcuts(QKeySequence::ZoomOut);
    m_zoomOut->setToolTip(tr("Zoom out (Ctrl+wheel down)"));
    m_export->setObjectName(QStringLiteral("exportDiagramAction"));
    m_export->setToolTip(tr("Save the diagram as an SVG or PNG picture"));
    for (QAction *action : {m_fit, m_zoomIn, m_zoomOut})
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    owner->addActions({m_fit, m_zoomIn, m_zoomOut});
    connect(m_fit, &QAction::triggered, m_view, &diagram::DiagramView::fitToWindow);
    connect(m_zoomIn, &QAction::triggered, m_view, [this] { m_view->zoomBy(1.25); });
    connect(m_zoomOut, &QAction::triggered, m_view, [this] { m_view->zoomBy(0.8); });
    connect(m_export, &QAction::triggered, this, &DiagramViewActions::exportInteractively);
}

QToolBar *DiagramViewActions::makeToolBar(QWidget *parent) const {
    auto *toolBar = new QToolBar(parent);
    toolBar->setObjectName(QStringLiteral("diagramToolBar"));
    toolBar->addActions({m_fit, m_zoomIn, m_zoomOut, m_export});
    return toolBar;
}

bool DiagramViewActions::exportTo(const QString &path, QString *error) {
    const bool svg =
        QFileInfo(path).suffix().compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0;
    const Status written =
        svg ? diagram::exportSvg(*m_scene, path) : diagram::exportPng(*m_scene, path);
    if (!written.ok() && error)
        *error = QString::fromStdString(written.error());
    return written.ok();
}

void DiagramViewActions::exportInteractively() {
    const QString base = m_exportBaseName.isEmpty() ? QStringLiteral("plan") : m_exportBaseName;
    const QString path = QFileDialog::getSaveFileName(m_owner, tr("Export diagram"), base + ".svg",
                                                      tr("SVG drawing (*.svg);;PNG image (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportTo(path, &error))
        QMessageBox::warning(m_owner, tr("Export diagram"), error);
}

} // namespace yalta::editor
