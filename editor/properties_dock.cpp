#include "editor/properties_dock.h"

#include "editor/commands/add_branch_command.h"
#include "editor/commands/add_sync_rule_command.h"
#include "editor/commands/declaration_table.h"
#include "editor/commands/move_branch_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/remove_branch_command.h"
#include "editor/commands/remove_sync_rule_command.h"
#include "editor/commands/rename_declaration_command.h"
#include "editor/commands/set_actual_command.h"
#include "editor/commands/set_guard_command.h"
#include "editor/commands/set_instance_class_command.h"
#include "editor/commands/set_node_name_command.h"
#include "editor/commands/set_plan_header_command.h"
#include "editor/commands/term_insertion.h"
#include "editor/commands/term_scope.h"
#include "editor/declaration_text.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/plan_document.h"
#include "editor/plan_snippet.h"
#include "lang/printer.h"
#include "lang/sync_graph.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <optional>
#include <utility>

namespace yalta::editor {

namespace {

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

// A line edit that proposes its text once editing is finished and the text changed.
QLineEdit *lineEdit(const QString &name,
                    const std::string &text,
                    std::function<void(const std::string &)> changed) {
    auto *edit = new QLineEdit(qs(text));
    edit->setObjectName(name);
    QObject::connect(edit, &QLineEdit::editingFinished, edit, [edit, text, changed] {
        const std::string now = edit->text().trimmed().toStdString();
        if (now != text)
            changed(now);
    });
    return edit;
}

// A combo box of names, the current one selected (added if it is not among them).
QComboBox *nameCombo(const QString &name,
                     QStringList names,
                     const std::string &current,
                     std::function<void(const std::string &)> changed) {
    auto *combo = new QComboBox;
    combo->setObjectName(name);
    if (!names.contains(qs(current)))
        names.prepend(qs(current));
    combo->addItems(names);
    combo->setCurrentText(qs(current));
    QObject::connect(combo, &QComboBox::textActivated, combo,
                     [current, changed](const QString &text) {
                         if (text.toStdString() != current)
                             changed(text.toStdString());
                     });
    return combo;
}

template<class Decls>
QStringList namesOf(const Decls &decls) {
    QStringList names;
    for (const auto &decl : decls)
        names << qs(decl.name.text);
    return names;
}

} // namespace

PropertiesDock::PropertiesDock(PlanDocument *document,
                               diagram::DiagramScene *scene,
                               QWidget *parent)
    : QDockWidget(tr("Properties"), parent)
    , m_document(document)
    , m_scene(scene) {
    setObjectName(QStringLiteral("propertiesDock"));
    setToolTip(tr("The properties of the selected node"));
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &PropertiesDock::rebuild);
    // The change is known at edited(); the form follows at changed(), once the diagrams
    // have shown the edit and their selection is the one to show.
    connect(m_document, &PlanDocument::edited, this,
            [this](const DocumentChange &change) { m_pendingChange = change; });
    connect(m_document, &PlanDocument::changed, this, [this] {
        if (std::optional<DocumentChange> change = std::exchange(m_pendingChange, std::nullopt))
            follow(*change);
    });
    rebuild();
}

namespace {

// The node `id` or one inside it ("0.1" holds "0.1.2"; "C:0" holds "C:0.1").
bool holds(const std::string &ancestor, const std::string &id) {
    return id.size() >= ancestor.size() && id.compare(0, ancestor.size(), ancestor) == 0
           && (id.size() == ancestor.size() || id[ancestor.size()] == '.');
}

} // namespace

// The form is made again only when the edit can change it: the whole text; a declaration
// edit that changes what the form shows of the declarations; the term at the node shown,
// inside it (its branches, a par's actions) or around it (a branch's place among its
// siblings, a node moved or taken out). Any other edit leaves every widget as it is.
void PropertiesDock::follow(const DocumentChange &change) {
    switch (change.kind) {
    case DocumentChange::Kind::Whole:
        break;
    case DocumentChange::Kind::Declarations:
        if (declarationsShown() == m_declarationsShown)
            return;
        break;
    case DocumentChange::Kind::Term:
        if (m_nodeId.empty()
            || (!holds(change.nodeId, m_nodeId) && !holds(m_nodeId, change.nodeId)))
            return;
        break;
    }
    rebuild();
}

void PropertiesDock::setScene(diagram::DiagramScene *scene) {
    if (scene == m_scene)
        return;
    disconnect(m_scene, nullptr, this, nullptr);
    m_scene = scene;
    connect(m_scene, &QGraphicsScene::selectionChanged, this, &PropertiesDock::rebuild);
    rebuild();
}

void PropertiesDock::push(QUndoCommand *command) {
    m_document->undoStack()->push(command);
}

// The old form goes later: its widgets may be the very ones whose signal led here.
void PropertiesDock::rebuild() {
    ++m_builds;
    if (m_form) {
        // Out of the dock now (findChild and the layout must see only the new form),
        // deleted once the signal that led here has returned.
        m_form->hide();
        m_form->setParent(nullptr);
        m_form->deleteLater();
    }
    m_form = new QWidget(this);
    auto *outer = new QVBoxLayout(m_form);
    auto *form = new QFormLayout;
    // A row too wide for the dock puts its field under its label rather than widening the
    // right column (issue 18: at 1280x720 the plan's form made it 360 px wide and left the
    // diagram 160).
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    outer->addLayout(form);
    outer->addStretch();
    setWidget(m_form);

    const std::vector<std::string> selected = m_scene->selectedIds();
    const lang::Node *node =
        selected.size() == 1 ? m_document->findNode(selected.front()) : nullptr;
    // The selection's id, not the node's: a class body's nodes are "CLASS:PATH" in its
    // diagram and for the commands, and numbered from "0" in the program.
    m_nodeId = node ? selected.front() : std::string();
    if (!node) {
        // The plan itself, when nothing of its diagram is selected (its root draws nothing).
        const bool plan = selected.empty() && commands::scopeOf(m_scene->rootId()).empty()
                          && m_document->program().plan;
        m_showsPlan = plan;
        m_declarationsShown = declarationsShown();
        auto *hint =
            new QLabel(plan ? tr("The plan; select a node of the diagram for its properties.")
                       : selected.empty() ? tr("Select a node of the diagram.")
                                          : tr("%1 nodes selected.").arg(selected.size()));
        hint->setWordWrap(true); // a sentence must not set the right column's width
        form->addRow(hint);
        if (plan)
            addPlanRows(form);
        return;
    }
    auto *title = new QLabel(
        QStringLiteral("<b>%1</b> %2").arg(qs(lang::nodeKeyword(node->kind)), qs(m_nodeId)));
    title->setObjectName(QStringLiteral("propertiesTitle"));
    form->addRow(title);
    const lang::Program &program = m_document->program();
    m_showsPlan = node->kind == lang::NodeKind::Seq && m_nodeId == commands::rootIdOf({});
    m_declarationsShown = declarationsShown();
    const std::string id = m_nodeId;
    auto rename = [this, id](const std::string &name) {
        push(new commands::SetNodeNameCommand(m_document, id, name));
    };
    switch (node->kind) {
    case lang::NodeKind::Act:
        addActionRows(form, *node);
        break;
    case lang::NodeKind::React:
        form->addRow(tr("Event"), nameCombo(QStringLiteral("eventCombo"), namesOf(program.events),
                                            node->name.text, rename));
        break;
    case lang::NodeKind::Alt:
        form->addRow(tr("Alternative number"),
                     lineEdit(QStringLiteral("altNumberEdit"), node->name.text, rename));
        addAddBranchRow(form, *node);
        break;
    case lang::NodeKind::Par:
        addParRows(form, *node);
        addAddBranchRow(form, *node);
        break;
    case lang::NodeKind::Cond:
        addGuardRows(form, *node);
        addAddBranchRow(form, *node);
        break;
    case lang::NodeKind::Tq:
        addGuardRows(form, *node);
        break;
    case lang::NodeKind::Seq:
        form->addRow(new QLabel(tr("A sequence of %1 instructions.").arg(node->children.size())));
        if (m_nodeId == commands::rootIdOf({}))
            addPlanRows(form);
        addBranchRows(form);
        break;
    case lang::NodeKind::Nothing:
        break;
    }
}

// What the form reads from the declarations, as text: an instance's declaration and its
// class (parameters), the names offered in its combo boxes (classes, events, sync graphs,
// conditions), a par's sync graph, the plan's header; and the node itself, which a
// renamed declaration renames too. Empty for a form that reads none.
std::string PropertiesDock::declarationsShown() const {
    using commands::DeclarationKind;
    const lang::Program &program = m_document->program();
    std::string shown;
    auto names = [&shown](const auto &decls) {
        for (const auto &decl : decls)
            shown += decl.name.text + ' ';
        shown += '\n';
    };
    if (m_showsPlan && program.plan) {
        shown = program.plan->name.text;
        for (const lang::Binding &param : program.plan->params)
            shown += ' ' + param.name.text + ' ' + printExpression(param.value);
        return shown;
    }
    const lang::Node *node = m_nodeId.empty() ? nullptr : m_document->findNode(m_nodeId);
    if (!node)
        return shown;
    const std::string scope = commands::scopeOf(m_nodeId);
    switch (node->kind) {
    case lang::NodeKind::Act: {
        shown = node->name.text + '\n';
        names(program.classes);
        const lang::ActionDecl *action = commands::findInstance(program, scope, node->name.text);
        if (!action)
            return shown;
        shown +=
            declarationText(program, {DeclarationKind::Instance, scope, node->name.text}, false);
        if (program.findClass(action->className.text))
            shown += declarationText(program, {DeclarationKind::Class, {}, action->className.text},
                                     false);
        return shown;
    }
    case lang::NodeKind::React:
        shown = node->name.text + '\n';
        names(program.events);
        return shown;
    case lang::NodeKind::Par: {
        shown = lang::printNode(*node) + '\n';
        static const std::vector<lang::SyncDecl> none;
        const std::vector<lang::SyncDecl> *syncs = commands::syncsIn(program, scope);
        for (const lang::SyncDecl &sync : syncs ? *syncs : none)
            shown +=
                declarationText(program, {DeclarationKind::Sync, scope, sync.name.text}, false);
        return shown;
    }
    case lang::NodeKind::Cond:
    case lang::NodeKind::Tq:
        names(program.conditions);
        return shown;
    default:
        return shown; // an alt's number and branches, a seq's instructions: the term's only
    }
}

void PropertiesDock::addActionRows(QFormLayout *form, const lang::Node &node) {
    const lang::Program &program = m_document->program();
    const std::string id = m_nodeId, instance = node.name.text;
    const std::string scope = commands::scopeOf(id);
    QLineEdit *instanceEdit =
        lineEdit(QStringLiteral("instanceEdit"), instance,
                 [this, id](const std::string &name) { renameAct(id, name); });
    instanceEdit->setToolTip(scope.empty()
                                 ? tr("A new name renames the action instance; the name of "
                                      "another declared instance makes this act run it")
                                 : tr("A new name renames the local action of %1; the name of "
                                      "another of its local actions makes this act run it")
                                       .arg(qs(scope)));
    form->addRow(tr("Instance"), instanceEdit);
    const lang::ActionDecl *action = commands::findInstance(program, scope, instance);
    if (!action) {
        form->addRow(new QLabel(
            scope.empty() ? tr("No action instance of this name is declared.")
                          : tr("%1 declares no local action of this name.").arg(qs(scope))));
        return;
    }
    form->addRow(
        tr("Class"),
        nameCombo(QStringLiteral("classCombo"), namesOf(program.classes), action->className.text,
                  [this, instance, scope](const std::string &cls) {
                      push(new commands::SetInstanceClassCommand(m_document, instance, cls, scope));
                  }));
    const lang::ClassDecl *cls = program.findClass(action->className.text);
    if (!cls)
        return;
    for (const lang::Name &param : cls->params) {
        std::string value;
        for (const lang::Binding &actual : action->actuals)
            if (actual.name.text == param.text)
                value = printExpression(actual.value);
        const std::string name = param.text;
        QLineEdit *edit = lineEdit(
            QStringLiteral("param_") + qs(name), value,
            [this, instance, name, scope](const std::string &text) {
                push(new commands::SetActualCommand(m_document, instance, name, text, scope));
            });
        edit->setToolTip(tr("An expression (language.md §4); applied when you press Enter"));
        form->addRow(qs(name), edit);
    }
}

// A name declared in the act's scope makes the act run that instance; a new name renames
// the instance the act runs, declaration and uses, when it is declared and the name free.
void PropertiesDock::renameAct(const std::string &nodeId, const std::string &name) {
    const lang::Program &program = m_document->program();
    const lang::Node *act = m_document->findNode(nodeId);
    const std::string scope = commands::scopeOf(nodeId);
    const commands::DeclarationRef declared{commands::DeclarationKind::Instance, scope,
                                            act ? act->name.text : std::string()};
    if (act && !commands::findInstance(program, scope, name)
        && commands::findInstance(program, scope, declared.name)
        && commands::canRename(program, declared, name).ok())
        push(new commands::RenameDeclarationCommand(m_document, declared, name));
    else
        push(new commands::SetNodeNameCommand(m_document, nodeId, name));
}

void PropertiesDock::addParRows(QFormLayout *form, const lang::Node &node) {
    const lang::Program &program = m_document->program();
    const std::string id = m_nodeId, sync = node.name.text;
    const std::string scope = commands::scopeOf(id);
    static const std::vector<lang::SyncDecl> none;
    const std::vector<lang::SyncDecl> *syncs = commands::syncsIn(program, scope);
    form->addRow(tr("Sync graph"),
                 nameCombo(QStringLiteral("syncCombo"),
                           QStringList{QStringLiteral("none")} + namesOf(syncs ? *syncs : none),
                           sync, [this, id](const std::string &name) {
                               push(new commands::SetNodeNameCommand(m_document, id, name));
                           }));
    const lang::SyncDecl *rules =
        lang::syncRulesOf(program, node, commands::scopeOwner(program, scope));
    if (!rules)
        return;
    for (std::size_t i = 0; i < rules->rules.size(); ++i) {
        const lang::SyncRule &rule = rules->rules[i];
        auto *row = new QWidget;
        auto *layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(
            new QLabel(QStringLiteral("(%1 %2 %3)")
                           .arg(rule.kind == lang::SyncKind::Before ? QStringLiteral("before")
                                                                    : QStringLiteral("with"),
                                qs(rule.first.text), qs(rule.second.text))));
        auto *remove = new QPushButton(tr("Remove"));
        remove->setObjectName(QStringLiteral("removeRule_%1").arg(i));
        remove->setToolTip(tr("Remove this rule from the sync graph"));
        connect(remove, &QPushButton::clicked, this, [this, sync, i, scope] {
            push(new commands::RemoveSyncRuleCommand(m_document, sync, i, scope));
        });
        layout->addWidget(remove);
        form->addRow(i == 0 ? tr("Rules") : QString(), row);
    }

    // A new rule between two of the par's actions.
    const lang::SyncGraph graph = lang::SyncGraph::build(node, nullptr);
    QStringList actions;
    for (std::size_t v = 0; v < graph.size(); ++v)
        actions << qs(graph.name(static_cast<int>(v)));
    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *kind = new QComboBox;
    kind->setObjectName(QStringLiteral("newRuleKind"));
    kind->addItems({QStringLiteral("before"), QStringLiteral("with")});
    auto *first = new QComboBox;
    first->setObjectName(QStringLiteral("newRuleFirst"));
    first->addItems(actions);
    auto *second = new QComboBox;
    second->setObjectName(QStringLiteral("newRuleSecond"));
    second->addItems(actions);
    auto *add = new QPushButton(tr("Add"));
    add->setObjectName(QStringLiteral("addRuleButton"));
    add->setToolTip(tr("Add the rule to the par's sync graph"));
    const std::size_t count = rules->rules.size();
    connect(add, &QPushButton::clicked, this, [this, sync, count, kind, first, second, scope] {
        lang::SyncRule rule;
        rule.kind = kind->currentIndex() == 0 ? lang::SyncKind::Before : lang::SyncKind::With;
        rule.first.text = first->currentText().toStdString();
        rule.second.text = second->currentText().toStdString();
        push(new commands::AddSyncRuleCommand(m_document, sync, count, rule, scope));
    });
    for (QWidget *w : {static_cast<QWidget *>(kind), static_cast<QWidget *>(first),
                       static_cast<QWidget *>(second), static_cast<QWidget *>(add)})
        layout->addWidget(w);
    form->addRow(tr("New rule"), row);
}

// A new branch holding `nothing`, at the end; a cond's before its otherwise branch, so
// that it can run, guarded by the first declared condition.
void PropertiesDock::addAddBranchRow(QFormLayout *form, const lang::Node &node) {
    const std::string id = m_nodeId;
    std::size_t at = node.children.size();
    std::optional<lang::Guard> guard;
    if (node.kind == lang::NodeKind::Cond) {
        if (!node.guards.empty() && node.guards.back().isOtherwise())
            at = node.guards.size() - 1;
        guard = commands::newBranchGuard(m_document->program());
    }
    auto *add = new QPushButton(tr("Add Branch"));
    add->setObjectName(QStringLiteral("addBranchButton"));
    add->setToolTip(tr("Add a branch holding nothing, to fill by drops"));
    connect(add, &QPushButton::clicked, this, [this, id, at, guard] {
        push(new commands::AddBranchCommand(m_document, id, at, lang::Node::seq({lang::Node{}}),
                                            guard));
    });
    form->addRow(tr("Branches"), add);
}

// A branch of a par, cond or alt: its place among its siblings, moved left or right (a
// cond's guard goes with it), or removed.
void PropertiesDock::addBranchRows(QFormLayout *form) {
    const std::optional<commands::ChildPlace> place = commands::placeOf(m_nodeId);
    const lang::Node *choice = place ? m_document->findNode(place->parentId) : nullptr;
    if (!choice || choice->kind == lang::NodeKind::Seq || choice->kind == lang::NodeKind::Tq)
        return;
    const std::size_t index = place->index, count = choice->children.size();
    const std::string choiceId = place->parentId;
    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto button = [this, layout](const QString &name, const QString &text, const QString &tip,
                                 bool enabled, std::function<void()> clicked) {
        auto *b = new QPushButton(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        b->setEnabled(enabled);
        connect(b, &QPushButton::clicked, this, std::move(clicked));
        layout->addWidget(b);
    };
    button(QStringLiteral("moveBranchLeft"), tr("Left"), tr("Move the branch one place left"),
           index > 0, [this, choiceId, index] {
               push(new commands::MoveBranchCommand(m_document, choiceId, index, index - 1));
               m_scene->selectIds({choiceId + '.' + std::to_string(index - 1)});
           });
    button(QStringLiteral("moveBranchRight"), tr("Right"), tr("Move the branch one place right"),
           index + 1 < count, [this, choiceId, index] {
               push(new commands::MoveBranchCommand(m_document, choiceId, index, index + 1));
               m_scene->selectIds({choiceId + '.' + std::to_string(index + 1)});
           });
    button(QStringLiteral("removeBranchButton"), tr("Remove"),
           tr("Remove the branch and what it holds"), count > 1, [this, choiceId, index] {
               m_scene->clearSelection();
               push(new commands::RemoveBranchCommand(m_document, choiceId, index));
           });
    form->addRow(tr("Branch %1 of %2").arg(index + 1).arg(count), row);
}

// The plan's name and parameters, each with its default expression (language.md §2).
void PropertiesDock::addPlanRows(QFormLayout *form) {
    const std::optional<lang::PlanDecl> &plan = m_document->program().plan;
    if (!plan)
        return;
    auto *message = new QLabel;
    message->setObjectName(QStringLiteral("planMessage"));
    message->setWordWrap(true);
    const std::string name = plan->name.text;
    const std::vector<lang::Binding> params = plan->params;
    // A refused edit says why and changes nothing; the message goes with the next edit.
    auto propose = [this, message](const std::string &newName,
                                   const std::vector<lang::Binding> &newParams) {
        const Status valid = commands::SetPlanHeaderCommand::check(newName, newParams);
        if (!valid.ok()) {
            message->setText(qs(valid.error()));
            return;
        }
        push(new commands::SetPlanHeaderCommand(m_document, newName, newParams));
    };
    auto valueOf = [message](const std::string &text) {
        std::optional<lang::Expr> value = parseExpression(text);
        if (!value)
            message->setText(tr("'%1' is no expression (language.md §4)").arg(qs(text)));
        return value;
    };
    QLineEdit *planName =
        lineEdit(QStringLiteral("planNameEdit"), name,
                 [propose, params](const std::string &newName) { propose(newName, params); });
    planName->setToolTip(tr("The plan's name; applied when you press Enter"));
    form->addRow(tr("Plan"), planName);
    for (std::size_t i = 0; i < params.size(); ++i) {
        const QString param = qs(params[i].name.text);
        auto *row = new QWidget;
        auto *layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        QLineEdit *value =
            lineEdit(QStringLiteral("planParam_") + param, printExpression(params[i].value),
                     [propose, valueOf, name, params, i](const std::string &text) {
                         std::vector<lang::Binding> changed = params;
                         if (std::optional<lang::Expr> v = valueOf(text)) {
                             changed[i].value = std::move(*v);
                             propose(name, changed);
                         }
                     });
        value->setToolTip(tr("The parameter's default, an expression (language.md §4)"));
        layout->addWidget(value);
        auto *remove = new QPushButton(tr("Remove"));
        remove->setObjectName(QStringLiteral("removePlanParam_") + param);
        remove->setToolTip(tr("Remove the parameter %1 from the plan").arg(param));
        connect(remove, &QPushButton::clicked, this, [propose, name, params, i] {
            std::vector<lang::Binding> changed = params;
            changed.erase(changed.begin() + static_cast<std::ptrdiff_t>(i));
            propose(name, changed);
        });
        layout->addWidget(remove);
        form->addRow(param, row);
    }

    auto *row = new QWidget;
    auto *layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *newName = new QLineEdit;
    newName->setObjectName(QStringLiteral("newPlanParamName"));
    newName->setPlaceholderText(tr("name"));
    newName->setToolTip(tr("The new parameter's name"));
    auto *newValue = new QLineEdit;
    newValue->setObjectName(QStringLiteral("newPlanParamValue"));
    newValue->setPlaceholderText(tr("default"));
    newValue->setToolTip(tr("The new parameter's default, an expression (language.md §4)"));
    auto *add = new QPushButton(tr("Add"));
    add->setObjectName(QStringLiteral("addPlanParamButton"));
    add->setToolTip(tr("Add the parameter to the plan"));
    connect(add, &QPushButton::clicked, this, [propose, valueOf, name, params, newName, newValue] {
        std::optional<lang::Expr> value = valueOf(newValue->text().trimmed().toStdString());
        if (!value)
            return;
        std::vector<lang::Binding> changed = params;
        changed.push_back(lang::Binding{lang::Name{newName->text().trimmed().toStdString(), {}},
                                        std::move(*value)});
        propose(name, changed);
    });
    // Short names and defaults: the two fields may be narrow.
    for (QLineEdit *edit : {newName, newValue})
        edit->setMinimumWidth(6 * edit->fontMetrics().averageCharWidth());
    for (QWidget *w : {static_cast<QWidget *>(newName), static_cast<QWidget *>(newValue),
                       static_cast<QWidget *>(add)})
        layout->addWidget(w);
    form->addRow(tr("New parameter"), row);
    form->addRow(message);
}

void PropertiesDock::addGuardRows(QFormLayout *form, const lang::Node &node) {
    const QStringList conditions =
        QStringList{QStringLiteral("T")} + namesOf(m_document->program().conditions);
    const std::string id = m_nodeId;
    for (std::size_t i = 0; i < node.guards.size(); ++i) {
        const QString label =
            node.kind == lang::NodeKind::Tq ? tr("Loop while") : tr("Branch %1 if").arg(i + 1);
        form->addRow(
            label,
            nameCombo(QStringLiteral("guard_%1").arg(i), conditions, node.guards[i].condition.text,
                      [this, id, i](const std::string &condition) {
                          push(new commands::SetGuardCommand(m_document, id, i, condition));
                      }));
    }
}

} // namespace yalta::editor
