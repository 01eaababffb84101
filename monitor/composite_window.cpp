#include "monitor/composite_window.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "monitor/rule_badges.h"
#include "monitor/run_session.h"
#include "monitor/status_feed.h"
#include "monitor/status_overlay.h"

#include <QLabel>
#include <QVBoxLayout>

namespace yalta::monitor {

CompositeWindow::CompositeWindow(StatusFeed *session,
                                 const QString &actId,
                                 const QString &instance,
                                 const lang::ClassDecl &cls,
                                 QWidget *parent)
    : QDockWidget(parent)
    , m_actId(actId)
    , m_instance(instance)
    , m_scene(new editor::diagram::DiagramScene(this))
    , m_view(new editor::diagram::DiagramView(m_scene))
    , m_overlay(new StatusOverlay(session, m_scene, actId + QLatin1Char(':'), this))
    // Rules fire in a live run only; a replay's feed has no rules to show.
    , m_rules(qobject_cast<RunSession *>(session) ? new RuleBadges(
                  qobject_cast<RunSession *>(session), m_scene, actId + QLatin1Char(':'), this)
                                                  : nullptr)
    , m_header(new QLabel) {
    setObjectName(QStringLiteral("compositeWindow_") + actId);
    setWindowTitle(
        tr("%1 (%2) — composite %3").arg(instance, QString::fromStdString(cls.name.text), actId));
    m_header->setObjectName(QStringLiteral("compositeHeader"));
    setFeatures(DockWidgetClosable | DockWidgetMovable | DockWidgetFloatable);
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_header);
    layout->addWidget(m_view);
    setWidget(content);
    m_scene->showTerm(*cls.body, session->program(), &cls);
    m_overlay->showAll();
    if (m_rules)
        m_rules->showAll();
    m_view->fitToWindow();
    setEnded(false);
}

void CompositeWindow::setEnded(bool ended) {
    m_ended = ended;
    m_header->setText(ended ? tr("<b>%1</b>: ended").arg(m_instance)
                            : tr("<b>%1</b>: running").arg(m_instance));
    setWindowTitle(windowTitle().section(QStringLiteral(" [ended]"), 0, 0)
                   + (ended ? QStringLiteral(" [ended]") : QString()));
}

} // namespace yalta::monitor
