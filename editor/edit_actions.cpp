#include "editor/edit_actions.h"

#include "editor/commands/add_declaration_command.h"
#include "editor/commands/delete_node_command.h"
#include "editor/commands/fresh_paste.h"
#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/remove_branch_command.h"
#include "editor/commands/term_insertion.h"
#include "editor/commands/term_scope.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/plan_document.h"
#include "editor/plan_snippet.h"
#include "lang/printer.h"

#include <QAction>
#include <QClipboard>
#include <QGuiApplication>
#include <QUndoStack>

namespace yalta::editor {

namespace {

bool isWithin(const std::string &id, const std::string &ancestor) {
    return id.size() > ancestor.size() && id.compare(0, ancestor.size(), ancestor) == 0
           && id[ancestor.size()] == '.';
}

} // namespace

EditActions::EditActions(PlanDocument *document, diagram::DiagramScene *scene, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_scene(scene)
    , m_cut(new QAction(tr("Cu&t"), this))
    , m_copy(new QAction(tr("&Copy"), this))
    , m_paste(new QAction(tr("&Paste"), this))
    , m_delete(new QAction(tr("&Delete"), this)) {
    m_cut->setObjectName(QStringLiteral("cutAction"));
    m_cut->setShortcuts(QKeySequence::Cut);
    m_cut->setStatusTip(tr("Move the selected nodes to the clipboard as plan text"));
    m_copy->setObjectName(QStringLiteral("copyAction"));
    m_copy->setShortcuts(QKeySequence::Copy);
    m_copy->setStatusTip(tr("Copy the selected nodes to the clipboard as plan text"));
    m_paste->setObjectName(QStringLiteral("pasteAction"));
    m_paste->setShortcuts(QKeySequence::Paste);
    m_paste->setStatusTip(tr("Insert the plan text of the clipboard after the selection"));
    m_delete->setObjectName(QStringLiteral("deleteAction"));
    m_delete->setShortcuts(QKeySequence::Delete);
    m_delete->setStatusTip(tr("Delete the selected nodes"));

    // The text view has its own copy: these act only where the diagram has the focus (the
    // owner adds them to the diagram's widget) or from the menu.
    for (QAction *action : {m_cut, m_copy, m_paste, m_delete})
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);

    connect(m_cut, &QAction::triggered, this, &EditActions::cut);
    connect(m_copy, &QAction::triggered, this, &EditActions::copy);
    connect(m_paste, &QAction::triggered, this, &EditActions::paste);
    connect(m_delete, &QAction::triggered, this, &EditActions::deleteSelection);
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &EditActions::updateEnabled);
    updateEnabled();
}

void EditActions::setScene(diagram::DiagramScene *scene) {
    if (scene == m_scene)
        return;
    disconnect(m_scene, nullptr, this, nullptr);
    m_scene = scene;
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &EditActions::updateEnabled);
    updateEnabled();
}

std::vector<std::string> EditActions::selectedSubtrees() const {
    std::vector<std::string> roots;
    for (const std::string &id : m_scene->selectedIds()) {
        if (!commands::placeOf(id))
            continue; // the root seq
        if (!roots.empty() && isWithin(id, roots.back()))
            continue; // preorder: an ancestor would be the last root kept
        roots.push_back(id);
    }
    return roots;
}

void EditActions::copy() {
    std::string text;
    for (const std::string &id : selectedSubtrees())
        if (const lang::Node *node = m_document->findNode(id))
            text += (text.empty() ? "" : "\n") + lang::printNode(*node);
    if (!text.empty())
        QGuiApplication::clipboard()->setText(QString::fromStdString(text));
}

void EditActions::cut() {
    copy();
    deleteSelection();
}

bool EditActions::paste() {
    Result<std::vector<lang::Node>> nodes =
        readInstructions(QGuiApplication::clipboard()->text().toStdString());
    if (!nodes) {
        emit refused(tr("Nothing pasted: %1").arg(QString::fromStdString(nodes.error())));
        return false;
    }
    const std::vector<std::string> selected = selectedSubtrees();
    const std::optional<commands::InsertionTarget> target =
        commands::insertionAfter(m_document->program(), m_scene->rootId(),
                                 selected.empty() ? std::string() : selected.back());
    if (!target)
        return false;
    const std::string &seqId = target->containerId;
    const std::size_t index = target->index;
    const std::string scope = commands::scopeOf(seqId);
    // Fresh instances and sync graphs for the pasted copy, so that the plan still checks.
    commands::FreshPaste fresh =
        commands::freshenPaste(m_document->program(), scope, std::move(nodes).value());
    const std::size_t count = fresh.nodes.size();
    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(tr("Paste"));
    for (lang::Program &instance : fresh.instances)
        stack->push(new commands::AddDeclarationCommand(
            m_document, commands::DeclarationKind::Instance, scope, std::move(instance)));
    for (lang::Program &sync : fresh.syncs)
        stack->push(new commands::AddDeclarationCommand(m_document, commands::DeclarationKind::Sync,
                                                        scope, std::move(sync)));
    stack->push(new commands::InsertNodesCommand(m_document, seqId, index, std::move(fresh.nodes)));
    stack->endMacro();
    std::vector<std::string> pasted;
    for (std::size_t i = 0; i < count; ++i)
        pasted.push_back(seqId + '.' + std::to_string(index + i));
    m_scene->selectIds(pasted);
    return true;
}

// In reverse preorder, so that each deletion leaves the ids of those still to come valid.
void EditActions::deleteSelection() {
    const std::vector<std::string> selected = selectedSubtrees();
    if (selected.empty())
        return;
    m_scene->clearSelection(); // the ids shift: what they name after the edit is not selected
    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(tr("Delete"));
    for (auto id = selected.rbegin(); id != selected.rend(); ++id) {
        const std::optional<commands::ChildPlace> place = commands::placeOf(*id);
        const lang::Node *parent = m_document->findNode(place->parentId);
        if (parent && parent->kind != lang::NodeKind::Seq)
            stack->push(
                new commands::RemoveBranchCommand(m_document, place->parentId, place->index));
        else
            stack->push(new commands::DeleteNodeCommand(m_document, *id));
    }
    stack->endMacro();
}

void EditActions::updateEnabled() {
    const bool any = !selectedSubtrees().empty();
    m_cut->setEnabled(any);
    m_copy->setEnabled(any);
    m_delete->setEnabled(any);
}

} // namespace yalta::editor
