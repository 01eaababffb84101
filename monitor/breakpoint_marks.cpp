#include "monitor/breakpoint_marks.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/breakpoint_mark_item.h"
#include "monitor/breakpoints.h"

namespace yalta::monitor {

BreakpointMarks::BreakpointMarks(Breakpoints *breakpoints,
                                 editor::diagram::DiagramScene *scene,
                                 QString prefix,
                                 QObject *parent)
    : QObject(parent)
    , m_breakpoints(breakpoints)
    , m_scene(scene)
    , m_prefix(std::move(prefix)) {
    connect(breakpoints, &Breakpoints::changed, this, &BreakpointMarks::update);
    update();
}

BreakpointMarks::~BreakpointMarks() {
    if (!m_scene)
        return; // the marks went with their nodes
    for (const auto &[id, mark] : m_marks)
        delete mark;
}

BreakpointMarkItem *BreakpointMarks::mark(const std::string &localId) const {
    auto it = m_marks.find(localId);
    return it == m_marks.end() ? nullptr : it->second;
}

void BreakpointMarks::update() {
    if (!m_scene)
        return;
    // Toggling is rare and the set small: a sweep of the marks and the set is enough.
    for (auto it = m_marks.begin(); it != m_marks.end();) {
        if (m_breakpoints->contains(m_prefix + QString::fromStdString(it->first))) {
            ++it;
            continue;
        }
        delete it->second;
        it = m_marks.erase(it);
    }
    for (const QString &runId : m_breakpoints->ids()) {
        if (!runId.startsWith(m_prefix))
            continue;
        const QString local = runId.mid(m_prefix.size());
        if (local.contains(QLatin1Char(':')) || m_marks.count(local.toStdString()))
            continue;
        if (editor::diagram::NodeItem *node = m_scene->nodeItem(local.toStdString()))
            m_marks[local.toStdString()] = new BreakpointMarkItem(node);
    }
}

} // namespace yalta::monitor
