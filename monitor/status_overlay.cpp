#include "monitor/status_overlay.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/run_session.h"

namespace yalta::monitor {

StatusOverlay::StatusOverlay(RunSession *session,
                             editor::diagram::DiagramScene *scene,
                             QString prefix,
                             QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_scene(scene)
    , m_prefix(std::move(prefix)) {
    connect(session, &RunSession::nodeStatusChanged, this, &StatusOverlay::statusChanged);
    connect(session, &RunSession::nodeIteration, this, &StatusOverlay::iterationChanged);
}

QString StatusOverlay::localId(const QString &runId) const {
    if (!runId.startsWith(m_prefix))
        return {};
    QString local = runId.mid(m_prefix.size());
    return local.contains(QLatin1Char(':')) ? QString() : local;
}

void StatusOverlay::statusChanged(const QString &runId, exec::NodeStatus status) {
    const QString local = localId(runId);
    if (!local.isNull())
        m_scene->setStatus(local.toStdString(), status);
}

void StatusOverlay::iterationChanged(const QString &runId, int iteration) {
    const QString local = localId(runId);
    if (local.isNull())
        return;
    if (editor::diagram::NodeItem *item = m_scene->nodeItem(local.toStdString()))
        item->setIteration(iteration);
}

void StatusOverlay::showAll() {
    const exec::Interpreter &interpreter = m_session->controller().interpreter();
    const std::string prefix = m_prefix.toStdString();
    for (editor::diagram::NodeItem *item : m_scene->nodeItems()) {
        const std::string runId = prefix + item->nodeId();
        item->setStatus(interpreter.status(runId));
        if (item->box().shape == editor::diagram::BoxShape::Tq)
            item->setIteration(interpreter.iterations(runId));
    }
}

} // namespace yalta::monitor
