#include "editor/palette_dock.h"

#include "editor/commands/add_declaration_command.h"
#include "editor/commands/add_instance_command.h"
#include "editor/commands/delete_node_command.h"
#include "editor/commands/insert_at_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/term_insertion.h"
#include "editor/commands/term_scope.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/drop_controller.h"
#include "editor/list_rows.h"
#include "editor/palette_list.h"
#include "editor/plan_document.h"
#include "editor/plan_snippet.h"

#include <QAction>
#include <QGraphicsView>
#include <QIcon>
#include <QListWidget>
#include <QMenu>
#include <QUndoStack>
#include <map>
#include <unordered_set>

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
// else a name the checker will point at. term is the term it goes into: alternative
// numbers are unique there.
lang::Node
construct(const std::string &keyword, const lang::Program &program, const lang::Node &term) {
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
        node.name.text = freshAltNumber(term, largest);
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

// Unique in the scope, and among the plan's instances too: a body's instance named like
// one of the plan's would be legal, but two of the same name confuse a reader.
std::string freshInstanceName(const lang::Program &program,
                              const std::string &scope,
                              const std::string &className) {
    for (int n = 1;; ++n) {
        const std::string name = className + "_" + std::to_string(n);
        if (!commands::findInstance(program, scope, name) && !program.findAction(name))
            return name;
    }
}

// Ctrl+Alt+letter, in the order of kConstructs.
const char kConstructKeys[] = {'P', 'C', 'A', 'T', 'R', 'N'};

void collectActNames(const lang::Node &node, std::unordered_set<std::string> &names) {
    if (node.kind == lang::NodeKind::Act)
        names.insert(node.name.text);
    for (const lang::Node &child : node.children)
        collectActNames(child, names);
}

// The id the first inserted instruction gets.
std::string insertedId(const commands::InsertionTarget &target) {
    switch (target.kind) {
    case commands::InsertionTarget::Kind::Instruction:
        return target.containerId + '.' + std::to_string(target.index);
    case commands::InsertionTarget::Kind::Body:
        return target.containerId + ".0";
    case commands::InsertionTarget::Kind::Branch:
        break;
    }
    return target.containerId + '.' + std::to_string(target.index) + ".0";
}

lang::ActType actTypeOf(const lang::ClassDecl &cls) {
    if (cls.kind == lang::ClassKind::Continuous)
        return lang::ActType::Cont;
    if (cls.kind == lang::ClassKind::Composite)
        return lang::ActType::Comp;
    return lang::ActType::Atom;
}

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

} // namespace

PaletteDock::PaletteDock(PlanDocument *document, diagram::DiagramScene *scene, QWidget *parent)
    : QDockWidget(tr("Palette"), parent)
    , m_document(document)
    , m_scene(scene)
    , m_list(new PaletteList(this))
    , m_insertMenu(new QMenu(tr("&Insert"), this)) {
    setObjectName(QStringLiteral("paletteDock"));
    m_list->setObjectName(QStringLiteral("paletteList"));
    m_list->setToolTip(tr("Double-click or press Enter to insert after the selected node, "
                          "or drag onto an insertion point of the diagram"));
    m_insertMenu->setObjectName(QStringLiteral("insertMenu"));
    setWidget(m_list);
    connect(m_list, &QListWidget::itemActivated, this, &PaletteDock::activate);
    connect(m_document, &PlanDocument::edited, this, &PaletteDock::follow);
    reload();
}

DropController *PaletteDock::acceptDropsOn(QGraphicsView *view, diagram::DiagramScene *scene) {
    auto *controller = new DropController(m_document, scene ? scene : m_scene, view, this, this);
    connect(controller, &DropController::refused, this, &PaletteDock::refused);
    // A class body's tab takes its controller with it when it closes.
    connect(view, &QObject::destroyed, controller, &QObject::deleteLater);
    if (!m_dropController)
        m_dropController = controller;
    return controller;
}

DropController *PaletteDock::dropController() const {
    return m_dropController;
}

void PaletteDock::setScene(diagram::DiagramScene *scene) {
    if (scene == m_scene)
        return;
    m_scene = scene;
    reload();
}

std::string PaletteDock::scope() const {
    return commands::scopeOf(m_scene->rootId());
}

// What one row of the palette shows: its entry, the icon of its kind, its tooltip.
struct PaletteDock::Entry {
    QString text;
    QString icon; // a resource, or none
    QString toolTip;
};

std::vector<PaletteDock::Entry> PaletteDock::entries() const {
    std::vector<Entry> entries;
    for (const QString &construct : kConstructs)
        entries.push_back({construct, {}, {}});
    const lang::Program &program = m_document->program();
    for (const lang::ClassDecl &cls : program.classes) {
        // The kind's icon, as on the diagram's boxes.
        const QString kind =
            QString::fromLatin1(lang::classKindName(cls.kind.value_or(lang::ClassKind::Atomic)));
        entries.push_back({qs(cls.name.text), QStringLiteral(":/icons/diagram/%1.svg").arg(kind),
                           tr("A new %1 action of class %2").arg(kind, qs(cls.name.text))});
    }
    // Declared instances the shown term does not use yet: declarations made elsewhere (a
    // file, the declarations panel) are placed from here. A class body names only its own.
    const std::string shownScope = scope();
    std::unordered_set<std::string> used;
    if (const commands::AddressedTerm term(program, shownScope); term.root())
        collectActNames(*term.root(), used);
    static const std::vector<lang::ActionDecl> none;
    const std::vector<lang::ActionDecl> *instances = commands::instancesIn(program, shownScope);
    for (const lang::ActionDecl &action : instances ? *instances : none) {
        if (used.contains(action.name.text) || kConstructs.contains(qs(action.name.text))
            || program.findClass(action.name.text))
            continue;
        entries.push_back(
            {qs(action.name.text), QStringLiteral(":/icons/diagram/atomic.svg"),
             (shownScope.empty() ? tr("The declared action %1 (class %2), not yet in the plan")
                                 : tr("The local action %1 (class %2), not yet in the body"))
                 .arg(qs(action.name.text), qs(action.className.text))});
    }
    return entries;
}

// Only what the change can alter: the classes and the declared instances (any
// declaration), or the instances the shown term uses (an edit of that term); an edit of
// another term (the plan's, while a class body is shown, or a body's) alters nothing here.
void PaletteDock::follow(const DocumentChange &change) {
    if (change.kind == DocumentChange::Kind::Term && commands::scopeOf(change.nodeId) != scope())
        return;
    reload();
}

// The rows that still show their entry keep their items (list_rows.h); the menu changes
// only when the entries do.
void PaletteDock::reload() {
    const QString current = m_list->currentItem() ? m_list->currentItem()->text() : QString();
    const std::vector<Entry> wanted = entries();
    constexpr int IconRole = Qt::UserRole;
    const bool changed = updateListRows(
        *m_list, static_cast<int>(wanted.size()),
        [&wanted](const QListWidgetItem &item, int row) {
            const Entry &entry = wanted[static_cast<std::size_t>(row)];
            return item.text() == entry.text && item.toolTip() == entry.toolTip
                   && item.data(IconRole).toString() == entry.icon;
        },
        [&wanted](int row) {
            const Entry &entry = wanted[static_cast<std::size_t>(row)];
            auto *item = new QListWidgetItem(entry.text);
            if (!entry.icon.isEmpty())
                item->setIcon(QIcon(entry.icon));
            item->setData(IconRole, entry.icon);
            item->setToolTip(entry.toolTip);
            return item;
        });
    if (!m_list->currentItem() || m_list->currentItem()->text() != current) {
        const QList<QListWidgetItem *> same = m_list->findItems(current, Qt::MatchExactly);
        if (!same.isEmpty())
            m_list->setCurrentItem(same.front());
    }
    if (changed || m_entryActions.empty())
        reloadMenu();
}

// An entry's action is kept while the entry is listed. The actions belong to the dock and
// go later: the one being triggered is still running when its insertion reloads the
// palette.
void PaletteDock::reloadMenu() {
    std::map<QString, QAction *> previous;
    for (QAction *action : m_entryActions)
        previous[action->text()] = action;
    m_entryActions.clear();
    m_insertMenu->clear(); // the separators; the actions are the dock's
    for (int row = 0; row < m_list->count(); ++row) {
        const QString entry = m_list->item(row)->text();
        QAction *action = nullptr;
        if (auto kept = previous.find(entry); kept != previous.end()) {
            action = kept->second;
            previous.erase(kept);
        } else {
            action = new QAction(entry, this);
            connect(action, &QAction::triggered, this, [this, entry] { insert(entry); });
            action->setObjectName(QStringLiteral("insert_") + entry);
            action->setToolTip(tr("Insert %1 after the selected node").arg(entry));
        }
        action->setIcon(m_list->item(row)->icon());
        const int extra = row - static_cast<int>(kConstructs.size());
        if (row < kConstructs.size())
            action->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key(kConstructKeys[row])));
        else
            action->setShortcut(extra < 9
                                    ? QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key(Qt::Key_1 + extra))
                                    : QKeySequence());
        m_insertMenu->addAction(action);
        m_entryActions.push_back(action);
        if (row + 1 == kConstructs.size())
            m_insertMenu->addSeparator();
    }
    for (const auto &[entry, action] : previous)
        action->deleteLater();
    m_insertMenu->addSeparator();
    m_insertMenu->addAction(findAction());
}

QAction *PaletteDock::findAction() {
    if (m_findAction)
        return m_findAction;
    m_findAction = new QAction(tr("Choose from the &Palette…"), this);
    connect(m_findAction, &QAction::triggered, this, [this] {
        show();
        raise();
        m_list->setFocus();
    });
    m_findAction->setObjectName(QStringLiteral("insertFromPalette"));
    m_findAction->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_I));
    m_findAction->setToolTip(tr("Go to the palette: type an entry's name, then Enter"));
    return m_findAction;
}

void PaletteDock::activate(QListWidgetItem *item) {
    if (item)
        insert(item->text());
}

bool PaletteDock::insert(const QString &entry) {
    return insertInto(entry, *m_scene);
}

bool PaletteDock::insertInto(const QString &entry, diagram::DiagramScene &scene) {
    const std::vector<std::string> selected = scene.selectedIds();
    const std::string last = selected.empty() ? std::string() : selected.back();
    // A selected `nothing` is a placeholder: the entry takes its place (issue 18).
    const lang::Node *node = last.empty() ? nullptr : m_document->findNode(last);
    const std::optional<commands::ChildPlace> place = commands::placeOf(last);
    const lang::Node *parent = place ? m_document->findNode(place->parentId) : nullptr;
    if (node && node->kind == lang::NodeKind::Nothing && parent
        && parent->kind == lang::NodeKind::Seq) {
        using Kind = commands::InsertionTarget::Kind;
        if (parent->children.size() == 1)
            return insertAt(entry, {Kind::Body, place->parentId, 0}, scene);
        return insertAt(entry, {Kind::Instruction, place->parentId, place->index + 1}, scene, last);
    }
    const std::optional<commands::InsertionTarget> target =
        commands::insertionAfter(m_document->program(), scene.rootId(), last);
    return target && insertAt(entry, *target, scene);
}

// A plan without conditions gives a new cond's first branch one of its own, true until
// edited, so that the cond does not start with two `(condition T)` (a warning).
void PaletteDock::declareFirstCondition(lang::Node &cond) {
    std::optional<lang::Expr> truth = parseExpression("true");
    if (!truth || cond.guards.empty())
        return;
    lang::Program fragment;
    lang::ConditionDecl condition;
    condition.name.text = "condition_1";
    condition.expr = std::move(*truth);
    fragment.conditions.push_back(std::move(condition));
    m_document->undoStack()->push(new commands::AddDeclarationCommand(
        m_document, commands::DeclarationKind::Condition, {}, std::move(fragment)));
    cond.guards.front().condition.text = "condition_1";
}

bool PaletteDock::insertAt(const QString &entry, const commands::InsertionTarget &target) {
    return insertAt(entry, target, *m_scene);
}

bool PaletteDock::insertAt(const QString &entry,
                           const commands::InsertionTarget &target,
                           diagram::DiagramScene &scene,
                           const std::string &replacedId) {
    const lang::Program &program = m_document->program();
    const std::string targetScope = commands::scopeOf(target.containerId);
    const commands::AddressedTerm term(program, targetScope);
    if (!term.root() || !commands::targetExists(*term.root(), target))
        return false;
    const std::string name = entry.toStdString();
    const bool isConstruct = kConstructs.contains(entry);
    const lang::ClassDecl *cls = isConstruct ? nullptr : program.findClass(name);
    const lang::ActionDecl *instance =
        isConstruct || cls ? nullptr : commands::findInstance(program, targetScope, name);
    const lang::ClassDecl *instanceClass =
        instance ? program.findClass(instance->className.text) : nullptr;
    if (!isConstruct && !cls && !instance)
        return false;

    QUndoStack *stack = m_document->undoStack();
    stack->beginMacro(tr("Insert %1").arg(entry));
    lang::Node node;
    if (cls) {
        lang::ActionDecl action;
        action.name.text = freshInstanceName(program, targetScope, name);
        action.className.text = name;
        node.kind = lang::NodeKind::Act;
        node.actType = actTypeOf(*cls);
        node.name.text = action.name.text;
        stack->push(new commands::AddInstanceCommand(m_document, std::move(action), targetScope));
    } else if (instance) {
        node.kind = lang::NodeKind::Act;
        node.actType = instanceClass ? actTypeOf(*instanceClass) : lang::ActType::Atom;
        node.name.text = name;
    } else {
        node = construct(name, program, *term.root());
        if (node.kind == lang::NodeKind::Cond && program.conditions.empty())
            declareFirstCondition(node);
    }
    std::vector<lang::Node> nodes;
    nodes.push_back(std::move(node));
    stack->push(new commands::InsertAtCommand(m_document, target, std::move(nodes)));
    if (!replacedId.empty()) {
        // The placeholder stands just before: the new instruction takes its id.
        stack->push(new commands::DeleteNodeCommand(m_document, replacedId));
        stack->endMacro();
        scene.selectIds({replacedId});
        return true;
    }
    stack->endMacro();
    scene.selectIds({insertedId(target)});
    return true;
}

} // namespace yalta::editor
