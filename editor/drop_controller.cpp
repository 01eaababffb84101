#include "editor/drop_controller.h"

#include "editor/commands/move_node_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/term_move.h"
#include "editor/commands/term_scope.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/insertion_marks_item.h"
#include "editor/diagram/node_item.h"
#include "editor/palette_dock.h"
#include "editor/palette_list.h"
#include "editor/plan_document.h"

#include <QApplication>
#include <QDrag>
#include <QDropEvent>
#include <QGraphicsView>
#include <QMimeData>
#include <QMouseEvent>
#include <QUndoStack>

namespace yalta::editor {

namespace {

QString paletteFormat() {
    return QString::fromLatin1(PaletteList::kMimeType);
}

QString nodeFormat() {
    return QString::fromLatin1(DropController::kNodeMimeType);
}

} // namespace

DropController::DropController(PlanDocument *document,
                               diagram::DiagramScene *scene,
                               QGraphicsView *view,
                               PaletteDock *palette,
                               QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_scene(scene)
    , m_view(view)
    , m_palette(palette)
    , m_marks(std::make_unique<diagram::InsertionMarksItem>()) {
    view->setAcceptDrops(true);
    view->viewport()->setAcceptDrops(true);
    view->viewport()->installEventFilter(this);
}

DropController::~DropController() {
    hideTargets();
}

std::vector<diagram::InsertionPoint> DropController::targetsFor(const std::string &movedId) const {
    std::vector<diagram::InsertionPoint> points =
        diagram::insertionPoints(m_scene->diagramLayout());
    if (movedId.empty())
        return points;
    const commands::AddressedTerm term(m_document->program(), commands::scopeOf(movedId));
    std::erase_if(points, [&](const diagram::InsertionPoint &point) {
        return !term.root() || !commands::checkMove(*term.root(), movedId, point.target).ok();
    });
    return points;
}

const std::vector<diagram::InsertionPoint> &DropController::shownTargets() const {
    return m_marks->points();
}

int DropController::highlighted() const {
    return m_marks->highlighted();
}

int DropController::pickAt(QPoint viewPos) const {
    const double zoom = m_view->transform().m11();
    return diagram::nearestInsertionPoint(m_marks->points(), m_view->mapToScene(viewPos),
                                          kPickDistance / (zoom > 0 ? zoom : 1));
}

Status DropController::moveNode(const std::string &nodeId,
                                const commands::InsertionTarget &target) {
    Status allowed = commands::MoveNodeCommand::check(m_document->program(), nodeId, target);
    if (!allowed.ok())
        return allowed;
    auto *command = new commands::MoveNodeCommand(m_document, nodeId, target);
    m_document->undoStack()->push(command); // redone: the command knows the new id
    m_scene->selectIds({command->movedId()});
    return succeeded();
}

bool DropController::eventFilter(QObject *watched, QEvent *event) {
    if (watched != m_view->viewport())
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::DragEnter:
        return dragOver(static_cast<QDropEvent *>(event), true);
    case QEvent::DragMove:
        return dragOver(static_cast<QDropEvent *>(event), false);
    case QEvent::DragLeave:
        hideTargets();
        return false;
    case QEvent::Drop:
        return drop(static_cast<QDropEvent *>(event));
    case QEvent::MouseButtonPress: {
        auto *mouse = static_cast<QMouseEvent *>(event);
        m_pressedId.clear();
        if (mouse->button() == Qt::LeftButton && mouse->modifiers() == Qt::NoModifier) {
            m_pressedId = instructionAt(mouse->position().toPoint());
            m_pressPos = mouse->position().toPoint();
        }
        return false; // the view still selects
    }
    case QEvent::MouseMove: {
        auto *mouse = static_cast<QMouseEvent *>(event);
        if (m_pressedId.empty() || !(mouse->buttons() & Qt::LeftButton)
            || (mouse->position().toPoint() - m_pressPos).manhattanLength()
                   < QApplication::startDragDistance())
            return false;
        startNodeDrag();
        return true;
    }
    case QEvent::MouseButtonRelease:
        m_pressedId.clear();
        return false;
    default:
        return QObject::eventFilter(watched, event);
    }
}

bool DropController::dragOver(QDropEvent *event, bool entering) {
    const QMimeData *data = event->mimeData();
    const bool entry = data->hasFormat(paletteFormat());
    if (!entry && !data->hasFormat(nodeFormat()))
        return false;
    if (entering || !m_marks->scene()) {
        const std::string moved = entry ? std::string() : data->data(nodeFormat()).toStdString();
        m_marks->setPoints(targetsFor(moved));
        if (!m_marks->scene())
            m_scene->addItem(m_marks.get());
    }
    const int picked = pickAt(event->position().toPoint());
    m_marks->setHighlighted(picked);
    if (entry || picked >= 0) {
        event->setDropAction(entry ? Qt::CopyAction : Qt::MoveAction);
        event->accept();
    } else {
        event->ignore(); // a node dropped away from every point goes nowhere
    }
    if (entering)
        event->accept(); // so that the moves that follow come here
    return true;
}

bool DropController::drop(QDropEvent *event) {
    const QMimeData *data = event->mimeData();
    const bool entry = data->hasFormat(paletteFormat());
    if (!entry && !data->hasFormat(nodeFormat()))
        return false;
    if (!m_marks->scene())
        m_marks->setPoints(
            targetsFor(entry ? std::string() : data->data(nodeFormat()).toStdString()));
    const int picked = pickAt(event->position().toPoint());
    const std::vector<diagram::InsertionPoint> points = m_marks->points();
    hideTargets();
    if (entry) {
        const QString name = QString::fromUtf8(data->data(paletteFormat()));
        if (picked >= 0)
            m_palette->insertAt(name, points[static_cast<std::size_t>(picked)].target, *m_scene);
        else
            dropAwayFromPoints(name, event->position().toPoint());
        event->setDropAction(Qt::CopyAction);
        event->accept();
        return true;
    }
    if (picked < 0) {
        event->ignore();
        return true;
    }
    const Status moved = moveNode(data->data(nodeFormat()).toStdString(),
                                  points[static_cast<std::size_t>(picked)].target);
    if (!moved.ok()) {
        emit refused(tr("Cannot move: %1").arg(QString::fromStdString(moved.error())));
        event->ignore();
        return true;
    }
    event->setDropAction(Qt::MoveAction);
    event->accept();
    return true;
}

// The deepest node under the cursor is where the entry goes (after it, or at the end of
// a seq); on the background, at the end of the term.
void DropController::dropAwayFromPoints(const QString &entry, QPoint viewPos) {
    std::vector<std::string> target;
    for (QGraphicsItem *item : m_view->items(viewPos))
        if (item->type() == diagram::NodeItem::Type) {
            target.push_back(static_cast<diagram::NodeItem *>(item)->nodeId());
            break;
        }
    m_scene->selectIds(target);
    m_palette->insertInto(entry, *m_scene);
}

void DropController::hideTargets() {
    if (m_marks->scene())
        m_marks->scene()->removeItem(m_marks.get());
}

// The instruction whose box is under the cursor (the root seq and branch seqs are not
// instructions, and sync links are left to the sync tool).
std::string DropController::instructionAt(QPoint viewPos) const {
    for (QGraphicsItem *item : m_view->items(viewPos)) {
        if (item->type() != diagram::NodeItem::Type)
            continue;
        const std::string &id = static_cast<diagram::NodeItem *>(item)->nodeId();
        const std::optional<commands::ChildPlace> place = commands::placeOf(id);
        const lang::Node *parent = place ? m_document->findNode(place->parentId) : nullptr;
        if (parent && parent->kind == lang::NodeKind::Seq)
            return id;
    }
    return {};
}

void DropController::startNodeDrag() {
    auto *drag = new QDrag(m_view->viewport());
    auto *data = new QMimeData;
    data->setData(nodeFormat(), QByteArray::fromStdString(m_pressedId));
    drag->setMimeData(data);
    m_pressedId.clear();
    drag->exec(Qt::MoveAction); // a nested event loop until the drop; it cleans up
    hideTargets();
}

} // namespace yalta::editor
