#include "monitor/status_overlay.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/status_feed.h"

namespace yalta::monitor {

StatusOverlay::StatusOverlay(StatusFeed *session,
                             editor::diagram::DiagramScene *scene,
                             QString prefix,
                             QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_scene(scene)
    , m_prefix(std::move(prefix)) {
    connect(session, &StatusFeed::nodeStatusChanged, this, &StatusOverlay::statusChanged);
    connect(session, &StatusFeed::nodeIteration, this, &StatusOverlay::iterationChanged);
    m_pulse.setInterval(kPulseMs);
    connect(&m_pulse, &QTimer::timeout, this, &StatusOverlay::beat);
}

void StatusOverlay::animate(const std::string &localId, exec::NodeStatus status) {
    editor::diagram::NodeItem *item = m_scene->nodeItem(localId);
    if (!item)
        return;
    using editor::diagram::BoxShape;
    const BoxShape shape = item->box().shape;
    const bool action =
        shape == BoxShape::Atomic || shape == BoxShape::Continuous || shape == BoxShape::Composite;
    if (action && status == exec::NodeStatus::Running) {
        m_running.insert(localId);
        if (!m_pulse.isActive())
            m_pulse.start();
        return;
    }
    if (m_running.erase(localId))
        item->setPulse(false);
    if (m_running.empty())
        m_pulse.stop();
}

void StatusOverlay::beat() {
    m_wide = !m_wide;
    for (const std::string &id : m_running)
        if (editor::diagram::NodeItem *item = m_scene->nodeItem(id))
            item->setPulse(m_wide);
}

QString StatusOverlay::localId(const QString &runId) const {
    if (!runId.startsWith(m_prefix))
        return {};
    QString local = runId.mid(m_prefix.size());
    return local.contains(QLatin1Char(':')) ? QString() : local;
}

void StatusOverlay::statusChanged(const QString &runId, exec::NodeStatus status) {
    const QString local = localId(runId);
    if (local.isNull())
        return;
    m_scene->setStatus(local.toStdString(), status);
    animate(local.toStdString(), status);
}

void StatusOverlay::iterationChanged(const QString &runId, int iteration) {
    const QString local = localId(runId);
    if (local.isNull())
        return;
    if (editor::diagram::NodeItem *item = m_scene->nodeItem(local.toStdString()))
        item->setIteration(iteration);
}

void StatusOverlay::showAll() {
    // The feed's view: a backup plan's window has ids prefixed with its name, and a resumed
    // run's nodes their original ids.
    const std::string prefix = m_prefix.toStdString();
    for (editor::diagram::NodeItem *item : m_scene->nodeItems()) {
        const std::string runId = prefix + item->nodeId();
        const exec::NodeStatus status = m_session->nodeStatus(runId);
        item->setStatus(status);
        animate(item->nodeId(), status);
        if (item->box().shape == editor::diagram::BoxShape::Tq)
            item->setIteration(m_session->nodeIterations(runId));
    }
}

} // namespace yalta::monitor
