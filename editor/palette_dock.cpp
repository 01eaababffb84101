#include "editor/palette_dock.h"

#include "editor/commands/add_instance_command.h"
#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/node_path.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/palette_list.h"
#include "editor/plan_document.h"

#include <QDropEvent>
#include <QGraphicsView>
#include <QIcon>
#include <QListWidget>
#include <QMimeData>
#include <QUndoStack>

namespace yalta::editor {

namespace {

const QStringList kConstructs = {QStringLiteral("par"),   QStringLiteral("cond"),
                                 QStringLiteral("alt"),   QStringLiteral("tq"),
                                 QStringLiteral("react"), QStringLiteral("nothing")};

lang::Node branch() {
    return lang::Node::seq({lang::Node{}});
}

lang::Guard guard(const std::string &condition) {
    lang::Guard g;
    g.condition.text = condition;
    return g;
}

// An alternative number not yet used in the plan: one more than the largest number.
std::string freshAltNumber(const lang::Node &node, long &largest) {
    if (node.kind == lang::NodeKind::Alt) {
        char *end = nullptr;
        const long number = std::strtol(node.name.text.c_str(), &end, 10);
        if (end && *end == '\0')
            largest = std::max(largest, number);
    }
    for (const lang::Node &child : node.children)
        freshAltNumber(child, largest);
    return std::to_string(largest + 1);
}

// The construct with placeholders: a declared condition or event where one is needed,
// else a name the checker will point at.
lang::Node construct(const std::string &keyword, const lang::Program &program) {
    lang::Node node;
    const std::string condition =
        program.conditions.empty() ? std::string("T") : program.conditions.front().name.text;
    if (keyword == "par") {
        node.kind = lang::NodeKind::Par;
        node.state = lang::State::Begin;
        node.name.text = "none";
        node.children = {branch(), branch()};
    } else if (keyword == "cond") {
        node.kind = lang::NodeKind::Cond;
        node.guards = {guard(condition), guard("T")};
        node.children = {branch(), branch()};
    } else if (keyword == "alt") {
        node.kind = lang::NodeKind::Alt;
        node.state = lang::State::Begin;
        long largest = 0;
        node.name.text = freshAltNumber(program.plan->body, largest);
        node.children = {branch(), branch()};
    } else if (keyword == "tq") {
        node.kind = lang::NodeKind::Tq;
        node.guards = {guard(condition)};
        node.children = {branch()};
    } else if (keyword == "react") {
        node.kind = lang::NodeKind::React;
        node.name.text = program.events.empty() ? "event" : program.events.front().name.text;
    }
    return node; // "nothing": the default node
}

std::string freshInstanceName(const lang::Program &program, const std::string &className) {
    for (int n = 1;; ++n) {
        const std::string name = className + "_" + std::to_string(n);
        if (!program.findAction(name))
            return name;
    }
}

lang::ActType actTypeOf(const lang::ClassDecl &cls) {
    if (cls.kind == lang::ClassKind::Continuous)
        return lang::ActType::Cont;
    if (cls.kind == lang::ClassKind::Composite)
        return lang::ActType::Comp;
    return lang::ActType::Atom;
}

} // namespace

PaletteDock::PaletteDock(PlanDocument *document, diagram::DiagramScene *scene, QWidget *parent)
    : QDockWidget(tr("Palette"), parent)
    , m_document(document)
    , m_scene(scene)
    , m_list(new PaletteList(this)) {
    setObjectName(QStringLiteral("paletteDock"));
    m_list->setObjectName(QStringLiteral("paletteList"));
    m_list->setToolTip(tr("Double-click or press Enter to insert after the selected node, "
                          "or drag onto a node of the diagram"));
    setWidget(m_list);
    connect(m_list, &QListWidget::itemActivated, this, &PaletteDock::activate);
    connect(m_document, &PlanDocument::changed, this, &PaletteDock::reload);
    reload();
}

void PaletteDock::acceptDropsOn(QGraphicsView *view) {
    m_dropView = view;
    view->setAcceptDrops(true);
    view->viewport()->setAcceptDrops(true);
    view->viewport()->installEventFilter(this);
}

// Drops reach the view's viewport; the scene's items take none, so the palette handles
// them before the view would hand them to the scene.
bool PaletteDock::eventFilter(QObject *watched, QEvent *event) {
    if (!m_dropView || watched != m_dropView->viewport())
        return QDockWidget::eventFilter(watched, event);
    const QString format = QString::fromLatin1(PaletteList::kMimeType);
    switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove: {
        auto *drag = static_cast<QDropEvent *>(event);
        if (!drag->mimeData()->hasFormat(format))
            return false;
        drag->acceptProposedAction();
        return true;
    }
    case QEvent::Drop: {
        auto *drop = static_cast<QDropEvent *>(event);
        if (!drop->mimeData()->hasFormat(format))
            return false;
        // The deepest node under the cursor is where the entry goes (after it, or at the
        // end of a seq); on the background, at the end of the plan.
        std::vector<std::string> target;
        for (QGraphicsItem *item : m_dropView->items(drop->position().toPoint()))
            if (item->type() == diagram::NodeItem::Type) {
                target.push_back(static_cast<diagram::NodeItem *>(item)->nodeId());
                break;
            }
        m_scene->selectIds(target);
        insert(QString::fromUtf8(drop->mimeData()->data(format)));
        drop->acceptProposedAction();
        return true;
    }
    default:
        return QDockWidget::eventFilter(watched, event);
    }
}

void PaletteDock::reload() {
    const QString current = m_list->currentItem() ? m_list->currentItem()->text() : QString();
    m_list->clear();
    m_list->addItems(kConstructs);
    for (const lang::ClassDecl &cls : m_document->program().classes) {
        auto *item = new QListWidgetItem(QString::fromStdString(cls.name.text), m_list);
        // The kind's icon, as on the diagram's boxes.
        item->setIcon(QIcon(QStringLiteral(":/icons/diagram/%1.svg")
                                .arg(QString::fromLatin1(lang::classKindName(
                                    cls.kind.value_or(lang::ClassKind::Atomic))))));
        item->setToolTip(tr("A new %1 action of class %2")
                             .arg(QString::fromLatin1(lang::classKindName(
                                      cls.kind.value_or(lang::ClassKind::Atomic))),
                                  item->text()));
    }
    const QList<QListWidgetItem *> same = m_list->findItems(current, Qt::MatchExactly);
    if (!same.isEmpty())
        m_list->setCurrentItem(same.front());
}

void PaletteDock::activate(QListWidgetItem *item) {
    if (item)
        insert(item->text());
}

bool PaletteDock::insert(const QString &entry) {
    const lang::Program &program = m_document->program();
    if (!program.plan)
        return false;
    const std::string name = entry.toStdString();
    const lang::ClassDecl *cls = kConstructs.contains(entry) ? nullptr : program.findClass(name);
    if (!kConstructs.contains(entry) && !cls)
        return false;

    // The insertion point: as paste does.
    std::string seqId = program.plan->body.id;
    std::size_t index = program.plan->body.children.size();
    const std::vector<std::string> selected = m_scene->selectedIds();
    if (!selected.empty()) {
        const lang::Node *target = m_document->findNode(selected.back());
        const std::optional<commands::ChildPlace> place = commands::placeOf(selected.back());
        if (target && target->kind == lang::NodeKind::Seq) {
            seqId = target->id;
            index = target->children.size();
        } else if (target && place) {
            const lang::Node *parent = m_document->findNode(place->parentId);
            if (parent && parent->kind == lang::NodeKind::Seq) {
                seqId = place->parentId;
                index = place->index + 1;
            }
        }
    }

    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(tr("Insert %1").arg(entry));
    lang::Node node;
    if (cls) {
        lang::ActionDecl action;
        action.name.text = freshInstanceName(program, name);
        action.className.text = name;
        node.kind = lang::NodeKind::Act;
        node.actType = actTypeOf(*cls);
        node.name.text = action.name.text;
        stack->push(new commands::AddInstanceCommand(m_document, std::move(action)));
    } else {
        node = construct(name, program);
    }
    stack->push(new commands::InsertNodesCommand(m_document, seqId, index, {std::move(node)}));
    stack->endMacro();
    m_scene->selectIds({seqId + '.' + std::to_string(index)});
    return true;
}

} // namespace yalta::editor
