#include "monitor/rule_badges.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "lang/printer.h"
#include "monitor/rule_badge.h"
#include "monitor/run_session.h"

namespace yalta::monitor {

RuleBadges::RuleBadges(RunSession *session,
                       editor::diagram::DiagramScene *scene,
                       QString prefix,
                       QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_scene(scene)
    , m_prefix(std::move(prefix))
    , m_classes(session->program()) {
    connect(session, &RunSession::nodeStatusChanged, this, &RuleBadges::statusChanged);
    connect(session, &RunSession::reacted, this, &RuleBadges::resolve);
    connect(session, &RunSession::ruleTriggered, this, &RuleBadges::fired);
}

QString RuleBadges::localId(const QString &runId) const {
    if (!runId.startsWith(m_prefix))
        return {};
    QString local = runId.mid(m_prefix.size());
    return local.contains(QLatin1Char(':')) ? QString() : local;
}

RuleBadge *RuleBadges::badge(const std::string &localId) const {
    editor::diagram::NodeItem *node = m_scene->nodeItem(localId);
    if (!node)
        return nullptr;
    for (QGraphicsItem *child : node->childItems())
        if (child->type() == RuleBadge::Type)
            return static_cast<RuleBadge *>(child);
    return nullptr;
}

void RuleBadges::statusChanged(const QString &runId, exec::NodeStatus status) {
    const QString local = localId(runId);
    if (local.isNull())
        return;
    const std::string id = local.toStdString();
    if (status == exec::NodeStatus::Running) {
        if (!badge(id))
            m_starting.insert(id);
    } else if (status != exec::NodeStatus::Trapped) {
        m_starting.erase(id);
        remove(id);
    }
}

void RuleBadges::resolve() {
    if (m_starting.empty())
        return;
    const std::string prefix = m_prefix.toStdString();
    for (const exec::Waiting &w : m_session->controller().interpreter().waiting()) {
        if (w.what != "action" || w.node.compare(0, prefix.size(), prefix) != 0)
            continue;
        const std::string local = w.node.substr(prefix.size());
        // An action that ended within its reaction is not waiting: its Done status
        // takes it out of m_starting.
        if (!m_starting.erase(local))
            continue;
        const lang::ClassDecl *cls = m_classes.classOf(w.name);
        editor::diagram::NodeItem *node = m_scene->nodeItem(local);
        if (!cls || cls->rules.empty() || !node)
            continue;
        QStringList rules;
        for (const lang::Rule &r : cls->rules)
            rules << QString::fromStdString(r.name.text + ": (when " + lang::printExpr(r.when)
                                            + ")");
        new RuleBadge(rules, node);
        m_byPath[w.name] = local;
    }
}

void RuleBadges::fired(double time, const QString &action, const QString &rule) {
    auto it = m_byPath.find(action.toStdString());
    if (it == m_byPath.end())
        return;
    if (RuleBadge *b = badge(it->second))
        b->fire(rule, time);
}

void RuleBadges::remove(const std::string &localId) {
    delete badge(localId);
    for (auto it = m_byPath.begin(); it != m_byPath.end();)
        it = it->second == localId ? m_byPath.erase(it) : std::next(it);
}

void RuleBadges::clear() {
    for (editor::diagram::NodeItem *item : m_scene->nodeItems())
        delete badge(item->nodeId());
    m_byPath.clear();
    m_starting.clear();
}

void RuleBadges::showAll() {
    for (editor::diagram::NodeItem *item : m_scene->nodeItems()) {
        const exec::NodeStatus s =
            m_session->controller().interpreter().status(m_prefix.toStdString() + item->nodeId());
        if ((s == exec::NodeStatus::Running || s == exec::NodeStatus::Trapped)
            && !badge(item->nodeId()))
            m_starting.insert(item->nodeId());
    }
    resolve();
}

} // namespace yalta::monitor
