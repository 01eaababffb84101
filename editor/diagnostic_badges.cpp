#include "editor/diagnostic_badges.h"

#include "editor/diagnostic_badge_item.h"
#include "editor/diagnostic_node.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/plan_document.h"

#include <QGraphicsView>
#include <map>

namespace yalta::editor {

DiagnosticBadges::DiagnosticBadges(PlanDocument *document,
                                   diagram::DiagramScene *scene,
                                   QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_scene(scene) {
    connect(m_document, &PlanDocument::changed, this, &DiagnosticBadges::refresh);
    refresh();
}

DiagnosticBadges::~DiagnosticBadges() {
    removeBadges();
}

DiagnosticBadgeItem *DiagnosticBadges::badge(const std::string &nodeId) const {
    for (DiagnosticBadgeItem *item : m_badges)
        if (item->nodeId() == nodeId)
            return item;
    return nullptr;
}

bool DiagnosticBadges::selectNodeAt(int line, int column) {
    if (!m_document->syntaxOk())
        return false;
    const std::string id = diagnosticNodeId(m_document->program(), lang::SourcePos{line, column});
    diagram::NodeItem *item = id.empty() ? nullptr : m_scene->nodeItem(id);
    if (!item)
        return false;
    m_scene->selectIds({id});
    for (QGraphicsView *view : m_scene->views())
        view->ensureVisible(item);
    return true;
}

void DiagnosticBadges::refresh() {
    removeBadges();
    if (!m_document->syntaxOk())
        return;
    struct Found {
        bool error = false;
        QStringList messages;
    };
    std::map<std::string, Found> byNode; // ordered by id, so badges come in a stable order
    for (const lang::Diagnostic &diagnostic : m_document->diagnostics()) {
        const std::string id = diagnosticNodeId(m_document->program(), diagnostic.pos);
        if (id.empty() || !m_scene->nodeItem(id))
            continue;
        Found &found = byNode[id];
        const bool error = diagnostic.severity == lang::Severity::Error;
        found.error = found.error || error;
        found.messages.append(QStringLiteral("%1:%2: %3: %4")
                                  .arg(diagnostic.pos.line)
                                  .arg(diagnostic.pos.column)
                                  .arg(error ? QStringLiteral("error") : QStringLiteral("warning"),
                                       QString::fromStdString(diagnostic.message)));
    }
    for (const auto &[id, found] : byNode) {
        auto *item =
            new DiagnosticBadgeItem(id, found.error, found.messages.join(QLatin1Char('\n')));
        item->placeOn(m_scene->nodeItem(id)->box().rect);
        m_scene->addItem(item);
        m_badges.push_back(item);
    }
}

void DiagnosticBadges::removeBadges() {
    if (m_scene)
        for (DiagnosticBadgeItem *item : m_badges)
            delete item;
    m_badges.clear();
}

} // namespace yalta::editor
