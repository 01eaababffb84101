#include "editor/class_body_view.h"

#include "editor/commands/delete_node_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/remove_branch_command.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/plan_document.h"

#include <QAction>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

namespace yalta::editor {

ClassBodyView::ClassBodyView(PlanDocument *document, const QString &className, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_className(className)
    , m_scene(new diagram::DiagramScene(this))
    , m_view(new diagram::DiagramView(m_scene, this)) {
    setObjectName(QStringLiteral("classBody_") + className);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);
    auto *deleteAction = new QAction(tr("Delete"), this);
    deleteAction->setShortcuts(QKeySequence::Delete);
    deleteAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(deleteAction, &QAction::triggered, this, &ClassBodyView::deleteSelection);
    addAction(deleteAction);
    connect(m_document, &PlanDocument::changed, this, &ClassBodyView::reload);
    reload();
}

void ClassBodyView::deleteSelection() {
    std::vector<std::string> ids = m_scene->selectedIds();
    // The body's root seq stays; later siblings first, so that the earlier ids still
    // name their nodes; a node inside another selected one goes with it.
    ids.erase(std::remove_if(ids.begin(), ids.end(),
                             [](const std::string &id) { return !commands::placeOf(id); }),
              ids.end());
    std::vector<std::string> outermost;
    for (const std::string &id : ids)
        if (std::none_of(outermost.begin(), outermost.end(), [&id](const std::string &outer) {
                return id.size() > outer.size() && id.compare(0, outer.size(), outer) == 0
                       && id[outer.size()] == '.';
            }))
            outermost.push_back(id);
    if (outermost.empty())
        return;
    m_scene->clearSelection(); // the ids shift: what they name after the edit is not selected
    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(tr("Delete"));
    for (auto it = outermost.rbegin(); it != outermost.rend(); ++it) {
        // A branch of a par, cond or alt goes as a branch, the way the plan's Delete does.
        const std::optional<commands::ChildPlace> place = commands::placeOf(*it);
        const lang::Node *parent = m_document->findNode(place->parentId);
        if (parent && parent->kind != lang::NodeKind::Seq)
            stack->push(
                new commands::RemoveBranchCommand(m_document, place->parentId, place->index));
        else
            stack->push(new commands::DeleteNodeCommand(m_document, *it));
    }
    stack->endMacro();
}

bool ClassBodyView::hasBody() const {
    const lang::ClassDecl *cls = m_document->program().findClass(m_className.toStdString());
    return cls && cls->kind == lang::ClassKind::Composite && cls->body;
}

void ClassBodyView::reload() {
    if (!m_document->syntaxOk() || !hasBody())
        return;
    const lang::ClassDecl *cls = m_document->program().findClass(m_className.toStdString());
    // The parser numbers a body from "0", as the main plan; renumbered under the class's
    // name, the items carry ids that address this body and no other term.
    lang::Node body = *cls->body;
    lang::assignIds(body, commands::bodyNodeId(cls->name.text, "0"));
    m_scene->showTerm(body, m_document->program(), cls);
    if (!m_fitted) {
        m_fitted = true;
        m_view->fitToWindow();
    }
}

} // namespace yalta::editor
