#include "editor/sync_rule_tool.h"

#include "editor/commands/add_sync_rule_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/set_node_name_command.h"
#include "editor/commands/term_scope.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/plan_document.h"
#include "lang/sync_graph.h"

#include <QGraphicsLineItem>
#include <QGraphicsView>
#include <QMouseEvent>
#include <QUndoStack>

namespace yalta::editor {

SyncRuleTool::SyncRuleTool(PlanDocument *document,
                           diagram::DiagramScene *scene,
                           QGraphicsView *view,
                           QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_scene(scene)
    , m_view(view) {
    m_view->viewport()->installEventFilter(this);
}

bool SyncRuleTool::addRule(const std::string &fromId,
                           const std::string &toId,
                           lang::SyncKind kind) {
    const lang::Node *from = m_document->findNode(fromId);
    const lang::Node *to = m_document->findNode(toId);
    if (!from || !to || from == to || from->kind != lang::NodeKind::Act
        || to->kind != lang::NodeKind::Act)
        return false;
    // The innermost par above `from` whose own graph has both actions as vertices.
    const lang::Program &program = m_document->program();
    std::optional<commands::ChildPlace> place = commands::placeOf(fromId);
    const lang::Node *par = nullptr;
    std::string parId; // as the diagram names it (a body's node ids are "CLASS:PATH")
    while (place && !par) {
        const lang::Node *ancestor = m_document->findNode(place->parentId);
        if (ancestor && ancestor->kind == lang::NodeKind::Par) {
            const lang::SyncGraph graph = lang::SyncGraph::build(*ancestor, nullptr);
            if (graph.find(from->name.text) >= 0 && graph.find(to->name.text) >= 0) {
                par = ancestor;
                parId = place->parentId;
            }
        }
        place = commands::placeOf(place->parentId);
    }
    if (!par)
        return false;

    lang::SyncRule rule;
    rule.kind = kind;
    rule.first.text = from->name.text;
    rule.second.text = to->name.text;
    QUndoStack *stack = m_document->undoStack();
    // A body's pars name the class's own sync graphs.
    const std::string scope = commands::scopeOf(parId);
    std::string sync = par->name.text;
    stack->beginMacro(tr("Add sync rule"));
    if (sync == "none") {
        int n = 1;
        do
            sync = "G" + std::to_string(n++);
        while (commands::findSyncIn(program, scope, sync));
        stack->push(new commands::SetNodeNameCommand(m_document, parId, sync));
    }
    const lang::SyncDecl *decl = commands::findSyncIn(m_document->program(), scope, sync);
    stack->push(new commands::AddSyncRuleCommand(m_document, sync, decl ? decl->rules.size() : 0,
                                                 rule, scope));
    stack->endMacro();
    return true;
}

std::string SyncRuleTool::actionAt(QPointF viewPos) const {
    for (QGraphicsItem *item : m_view->items(viewPos.toPoint())) {
        if (item->type() != diagram::NodeItem::Type)
            continue;
        const auto *node = static_cast<diagram::NodeItem *>(item);
        const diagram::BoxShape shape = node->box().shape;
        if (shape == diagram::BoxShape::Atomic || shape == diagram::BoxShape::Continuous
            || shape == diagram::BoxShape::Composite)
            return node->nodeId();
        return {};
    }
    return {};
}

// Shift+press on an action starts a rule; the view's own selection and rubber band are
// kept out of it until the release.
bool SyncRuleTool::eventFilter(QObject *watched, QEvent *event) {
    if (watched != m_view->viewport())
        return QObject::eventFilter(watched, event);
    auto *mouse = static_cast<QMouseEvent *>(event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        if (mouse->button() != Qt::LeftButton || !(mouse->modifiers() & Qt::ShiftModifier))
            return false;
        m_from = actionAt(mouse->position());
        if (m_from.empty())
            return false;
        m_kind = mouse->modifiers() & Qt::ControlModifier ? lang::SyncKind::With
                                                          : lang::SyncKind::Before;
        const QPointF start = m_view->mapToScene(mouse->position().toPoint());
        m_rubber = m_scene->addLine(QLineF(start, start),
                                    QPen(QColor(0x1a, 0x73, 0xe8), 1.5, Qt::DashLine));
        m_rubber->setZValue(2e6);
        return true;
    }
    case QEvent::MouseMove:
        if (!m_rubber)
            return false;
        m_rubber->setLine(
            QLineF(m_rubber->line().p1(), m_view->mapToScene(mouse->position().toPoint())));
        return true;
    case QEvent::MouseButtonRelease: {
        if (!m_rubber)
            return false;
        const std::string from = m_from, to = actionAt(mouse->position());
        endDrag();
        if (!to.empty())
            addRule(from, to, m_kind);
        return true;
    }
    default:
        return QObject::eventFilter(watched, event);
    }
}

void SyncRuleTool::endDrag() {
    delete m_rubber;
    m_rubber = nullptr;
    m_from.clear();
}

} // namespace yalta::editor
