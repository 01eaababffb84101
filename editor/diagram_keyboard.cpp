#include "editor/diagram_keyboard.h"

#include "editor/commands/move_branch_command.h"
#include "editor/commands/move_node_command.h"
#include "editor/commands/node_path.h"
#include "editor/diagram/box_navigation.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/plan_document.h"

#include <QAction>
#include <QGraphicsView>
#include <QKeyEvent>
#include <QUndoStack>

namespace yalta::editor {

DiagramKeyboard::DiagramKeyboard(PlanDocument *document,
                                 diagram::DiagramScene *scene,
                                 QGraphicsView *view,
                                 QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_scene(scene)
    , m_view(view)
    , m_moveUp(new QAction(tr("Move &Up"), this))
    , m_moveDown(new QAction(tr("Move &Down"), this))
    , m_branchLeft(new QAction(tr("Move Branch &Left"), this))
    , m_branchRight(new QAction(tr("Move Branch &Right"), this)) {
    m_moveUp->setObjectName(QStringLiteral("moveUpAction"));
    m_moveUp->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Up));
    m_moveUp->setToolTip(tr("Move the selected instruction up in its sequence (Alt+Up)"));
    m_moveDown->setObjectName(QStringLiteral("moveDownAction"));
    m_moveDown->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Down));
    m_moveDown->setToolTip(tr("Move the selected instruction down in its sequence (Alt+Down)"));
    m_branchLeft->setObjectName(QStringLiteral("moveBranchLeftAction"));
    m_branchLeft->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Left));
    m_branchLeft->setToolTip(tr("Move the selected branch one place left (Alt+Left)"));
    m_branchRight->setObjectName(QStringLiteral("moveBranchRightAction"));
    m_branchRight->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Right));
    m_branchRight->setToolTip(tr("Move the selected branch one place right (Alt+Right)"));
    connect(m_moveUp, &QAction::triggered, this, [this] { moveSelection(-1); });
    connect(m_moveDown, &QAction::triggered, this, [this] { moveSelection(+1); });
    connect(m_branchLeft, &QAction::triggered, this, [this] { moveBranch(-1); });
    connect(m_branchRight, &QAction::triggered, this, [this] { moveBranch(+1); });
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &DiagramKeyboard::updateEnabled);
    connect(m_document, &PlanDocument::changed, this, &DiagramKeyboard::updateEnabled);
    m_view->installEventFilter(this);
    updateEnabled();
}

void DiagramKeyboard::setDiagram(diagram::DiagramScene *scene, QGraphicsView *view) {
    if (scene == m_scene && view == m_view)
        return;
    disconnect(m_scene, nullptr, this, nullptr);
    m_view->removeEventFilter(this);
    m_scene = scene;
    m_view = view;
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &DiagramKeyboard::updateEnabled);
    m_view->installEventFilter(this);
    updateEnabled();
}

std::string DiagramKeyboard::selectedInstruction() const {
    const std::vector<std::string> selected = m_scene->selectedIds();
    if (selected.size() != 1)
        return {};
    const std::optional<commands::ChildPlace> place = commands::placeOf(selected.front());
    const lang::Node *parent = place ? m_document->findNode(place->parentId) : nullptr;
    return parent && parent->kind == lang::NodeKind::Seq ? selected.front() : std::string();
}

bool DiagramKeyboard::moveSelection(int step) {
    const std::string id = selectedInstruction();
    if (id.empty())
        return false;
    const commands::ChildPlace place = *commands::placeOf(id);
    const lang::Node *seq = m_document->findNode(place.parentId);
    if ((step < 0 && place.index == 0) || (step > 0 && place.index + 1 >= seq->children.size()))
        return false;
    // Before the previous instruction, or after the next one.
    const commands::InsertionTarget target{commands::InsertionTarget::Kind::Instruction,
                                           place.parentId,
                                           step < 0 ? place.index - 1 : place.index + 2};
    if (!commands::MoveNodeCommand::check(m_document->program(), id, target).ok())
        return false;
    auto *command = new commands::MoveNodeCommand(m_document, id, target);
    m_document->undoStack()->push(command);
    m_scene->selectIds({command->movedId()});
    return true;
}

// A branch of a par, cond or alt (a tq's body has no siblings).
std::string DiagramKeyboard::selectedBranch() const {
    const std::vector<std::string> selected = m_scene->selectedIds();
    if (selected.size() != 1)
        return {};
    const std::optional<commands::ChildPlace> place = commands::placeOf(selected.front());
    const lang::Node *parent = place ? m_document->findNode(place->parentId) : nullptr;
    const bool branching =
        parent
        && (parent->kind == lang::NodeKind::Par || parent->kind == lang::NodeKind::Cond
            || parent->kind == lang::NodeKind::Alt);
    return branching ? selected.front() : std::string();
}

bool DiagramKeyboard::moveBranch(int step) {
    const std::string id = selectedBranch();
    if (id.empty())
        return false;
    const commands::ChildPlace place = *commands::placeOf(id);
    const lang::Node *choice = m_document->findNode(place.parentId);
    if ((step < 0 && place.index == 0) || (step > 0 && place.index + 1 >= choice->children.size()))
        return false;
    const std::size_t to = step < 0 ? place.index - 1 : place.index + 1;
    m_document->undoStack()->push(
        new commands::MoveBranchCommand(m_document, place.parentId, place.index, to));
    m_scene->selectIds({place.parentId + '.' + std::to_string(to)});
    return true;
}

bool DiagramKeyboard::navigate(diagram::Direction direction) {
    const diagram::DiagramLayout &layout = m_scene->diagramLayout();
    if (layout.boxes.empty())
        return false;
    const std::vector<std::string> selected = m_scene->selectedIds();
    int next = -1;
    if (selected.empty()) {
        next = layout.boxes.size() > 1 ? 1 : 0; // the root seq draws nothing: its first child
    } else {
        next = diagram::neighbourBox(layout, layout.find(selected.back()), direction);
    }
    if (next < 0)
        return false;
    const diagram::NodeBox &box = layout.boxes[static_cast<std::size_t>(next)];
    m_scene->selectIds({box.id});
    m_view->ensureVisible(box.rect);
    return true;
}

bool DiagramKeyboard::eventFilter(QObject *watched, QEvent *event) {
    if (watched != m_view || event->type() != QEvent::KeyPress)
        return QObject::eventFilter(watched, event);
    const auto *key = static_cast<QKeyEvent *>(event);
    if (key->modifiers() != Qt::NoModifier && key->modifiers() != Qt::KeypadModifier)
        return false;
    diagram::Direction direction;
    switch (key->key()) {
    case Qt::Key_Up:
        direction = diagram::Direction::Up;
        break;
    case Qt::Key_Down:
        direction = diagram::Direction::Down;
        break;
    case Qt::Key_Left:
        direction = diagram::Direction::Left;
        break;
    case Qt::Key_Right:
        direction = diagram::Direction::Right;
        break;
    default:
        return false;
    }
    navigate(direction);
    return true; // the view would scroll instead
}

void DiagramKeyboard::updateEnabled() {
    const bool one = !selectedInstruction().empty();
    m_moveUp->setEnabled(one);
    m_moveDown->setEnabled(one);
    const bool branch = !selectedBranch().empty();
    m_branchLeft->setEnabled(branch);
    m_branchRight->setEnabled(branch);
}

} // namespace yalta::editor
