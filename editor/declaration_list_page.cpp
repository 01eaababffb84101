#include "editor/declaration_list_page.h"

#include "editor/commands/add_declaration_command.h"
#include "editor/commands/declaration_table.h"
#include "editor/commands/remove_declaration_command.h"
#include "editor/commands/rename_declaration_command.h"
#include "editor/commands/replace_declaration_command.h"
#include "editor/declaration_text.h"
#include "editor/plan_document.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace yalta::editor {

namespace {

using commands::DeclarationKind;

QString templateText(DeclarationKind kind) {
    switch (kind) {
    case DeclarationKind::Relation:
        return QStringLiteral("(relation name 1)");
    case DeclarationKind::Event:
        return QStringLiteral("(event name \"what happens\")");
    case DeclarationKind::Condition:
        return QStringLiteral("(condition name (at effecteur lieu))");
    case DeclarationKind::Class:
        return QStringLiteral("(class name (kind atomic))");
    case DeclarationKind::Instance:
        return QStringLiteral("(action name class (param value))");
    case DeclarationKind::Sync:
        return QStringLiteral("(sync name (before action1 action2) (with action3 action4))");
    case DeclarationKind::Rule:
        return QStringLiteral("(rule name (when (< *battery 10)) (then (alarm \"low battery\")))");
    }
    return {};
}

// A list row: the canonical text on one line.
QString oneLine(const std::string &text) {
    return QString::fromStdString(text).simplified();
}

} // namespace

DeclarationListPage::DeclarationListPage(PlanDocument *document,
                                         DeclarationKind kind,
                                         QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_kind(kind)
    , m_list(new QListWidget(this))
    , m_message(new QLabel(this)) {
    setObjectName(QStringLiteral("declarations_") + commands::declarationKeyword(kind));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    if (kind == DeclarationKind::Instance || kind == DeclarationKind::Sync) {
        m_scope = new QComboBox(this);
        m_scope->setObjectName(QStringLiteral("scopeCombo"));
        m_scope->setToolTip(kind == DeclarationKind::Instance
                                ? tr("The plan's instances, or a composite class's local ones")
                                : tr("The plan's sync graphs, or a composite class's local ones"));
        layout->addWidget(m_scope);
        connect(m_scope, &QComboBox::activated, this, &DeclarationListPage::reload);
    }
    m_list->setObjectName(QStringLiteral("declarationList"));
    m_list->setToolTip(tr("The declarations of this kind; double-click one to edit it"));
    layout->addWidget(m_list);
    auto *buttons = new QHBoxLayout;
    const auto button = [&](const QString &label, const QString &tip, auto slot) {
        auto *b = new QPushButton(label, this);
        b->setToolTip(tip);
        buttons->addWidget(b);
        connect(b, &QPushButton::clicked, this, slot);
    };
    button(tr("Add…"), tr("Declare a new one, typed as the file would say it"),
           &DeclarationListPage::addInteractively);
    button(tr("Edit…"), tr("Change the selected declaration's text"),
           &DeclarationListPage::editInteractively);
    button(tr("Rename…"), tr("Rename it and every use of it"),
           &DeclarationListPage::renameInteractively);
    button(tr("Remove"), tr("Remove it (refused while it is used)"),
           [this] { remove(selectedName()); });
    layout->addLayout(buttons);
    m_message->setObjectName(QStringLiteral("declarationMessage"));
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #b00020"));
    layout->addWidget(m_message);
    m_message->hide();
    // An edit of the plan's term leaves every declaration as it was: no reload, so a
    // 5,000-instance list is not rebuilt for each box drawn.
    connect(m_document, &PlanDocument::edited, this, [this](const DocumentChange &change) {
        if (change.mayChangeDeclarations())
            reload();
    });
    connect(m_list, &QListWidget::itemDoubleClicked, this, &DeclarationListPage::editInteractively);
    reload();
}

QString DeclarationListPage::scope() const {
    return m_scope ? m_scope->currentData().toString() : QString();
}

void DeclarationListPage::setScope(const QString &className) {
    if (!m_scope)
        return;
    const int index = m_scope->findData(className);
    if (index >= 0)
        m_scope->setCurrentIndex(index);
    reload();
}

QString DeclarationListPage::message() const {
    return m_message->text();
}

void DeclarationListPage::reload() {
    const lang::Program &program = m_document->program();
    if (m_scope) {
        const QString current = scope();
        m_scope->clear();
        m_scope->addItem(tr("the plan"), QString());
        for (const lang::ClassDecl &cls : program.classes)
            if (cls.kind == lang::ClassKind::Composite)
                m_scope->addItem(tr("class %1").arg(QString::fromStdString(cls.name.text)),
                                 QString::fromStdString(cls.name.text));
        m_scope->setCurrentIndex(std::max(0, m_scope->findData(current)));
    }
    const QString selected = selectedName();
    m_list->clear();
    const std::string where = scope().toStdString();
    const std::vector<std::string> names = commands::declarationNames(program, m_kind, where);
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string &name = names[i];
        // The row shows the declaration; its comments, kept by every edit, in the tooltip.
        // By its place in the list: a search by name per row is quadratic (50,000
        // instances took 8 s to list).
        // The item is filled before it joins the list, which would announce every change.
        const lang::Program fragment = commands::copyDeclarationAt(program, m_kind, where, i);
        auto *item = new QListWidgetItem(oneLine(fragmentText(fragment, m_kind, false)));
        item->setToolTip(QString::fromStdString(fragmentText(fragment, m_kind, true)));
        item->setData(Qt::UserRole, QString::fromStdString(name));
        m_list->addItem(item);
        if (item->data(Qt::UserRole).toString() == selected)
            m_list->setCurrentItem(item);
    }
}

Status DeclarationListPage::report(Status status) {
    m_message->setText(status.ok() ? QString() : QString::fromStdString(status.error()));
    m_message->setVisible(!status.ok()); // no room taken while there is nothing to say
    return status;
}

QString DeclarationListPage::selectedName() const {
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(Qt::UserRole).toString() : QString();
}

Status DeclarationListPage::add(const QString &text) {
    Result<lang::Program> parsed = parseDeclaration(m_kind, text.toStdString());
    if (!parsed.ok())
        return report(Status::failure(parsed.error()));
    const std::string where = scope().toStdString();
    const std::string name = commands::fragmentName(parsed.value(), m_kind);
    if (Status free = commands::canAdd(m_document->program(), m_kind, where, name); !free.ok())
        return report(free);
    m_document->undoStack()->push(
        new commands::AddDeclarationCommand(m_document, m_kind, where, std::move(parsed).value()));
    return report(succeeded());
}

Status DeclarationListPage::edit(const QString &name, const QString &text) {
    Result<lang::Program> parsed = parseDeclaration(m_kind, text.toStdString());
    if (!parsed.ok())
        return report(Status::failure(parsed.error()));
    const commands::DeclarationRef ref{m_kind, scope().toStdString(), name.toStdString()};
    if (!commands::declarationIndex(m_document->program(), ref))
        return report(Status::failure("there is no '" + ref.name + "' to edit"));
    if (commands::fragmentName(parsed.value(), m_kind) != ref.name)
        return report(Status::failure("the text names another declaration: rename '" + ref.name
                                      + "' with Rename"));
    m_document->undoStack()->push(
        new commands::ReplaceDeclarationCommand(m_document, ref, std::move(parsed).value()));
    return report(succeeded());
}

Status DeclarationListPage::rename(const QString &name, const QString &newName) {
    const commands::DeclarationRef ref{m_kind, scope().toStdString(), name.toStdString()};
    if (Status ok = commands::canRename(m_document->program(), ref, newName.toStdString());
        !ok.ok())
        return report(ok);
    m_document->undoStack()->push(
        new commands::RenameDeclarationCommand(m_document, ref, newName.toStdString()));
    return report(succeeded());
}

Status DeclarationListPage::remove(const QString &name) {
    const commands::DeclarationRef ref{m_kind, scope().toStdString(), name.toStdString()};
    if (Status ok = commands::canRemove(m_document->program(), ref); !ok.ok())
        return report(ok);
    m_document->undoStack()->push(new commands::RemoveDeclarationCommand(m_document, ref));
    return report(succeeded());
}

void DeclarationListPage::addInteractively() {
    bool accepted = false;
    const QString text = QInputDialog::getMultiLineText(
        this, tr("Add"), tr("The declaration, as the file would say it:"), templateText(m_kind),
        &accepted);
    if (accepted)
        add(text);
}

void DeclarationListPage::editInteractively() {
    const QString name = selectedName();
    if (name.isEmpty())
        return;
    const std::string current = declarationText(
        m_document->program(),
        commands::DeclarationRef{m_kind, scope().toStdString(), name.toStdString()});
    bool accepted = false;
    const QString text =
        QInputDialog::getMultiLineText(this, tr("Edit %1").arg(name), tr("The declaration:"),
                                       QString::fromStdString(current), &accepted);
    if (accepted)
        edit(name, text);
}

void DeclarationListPage::renameInteractively() {
    const QString name = selectedName();
    if (name.isEmpty())
        return;
    bool accepted = false;
    const QString newName = QInputDialog::getText(this, tr("Rename %1").arg(name), tr("New name:"),
                                                  QLineEdit::Normal, name, &accepted);
    if (accepted && newName != name)
        rename(name, newName);
}

} // namespace yalta::editor
