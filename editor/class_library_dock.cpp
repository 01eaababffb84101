#include "editor/class_library_dock.h"

#include "editor/commands/add_declaration_command.h"
#include "editor/commands/declaration_table.h"
#include "editor/commands/remove_declaration_command.h"
#include "editor/commands/rename_declaration_command.h"
#include "editor/commands/replace_declaration_command.h"
#include "editor/declaration_text.h"
#include "editor/plan_document.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QUndoStack>
#include <QVBoxLayout>

namespace yalta::editor {

namespace {

using commands::DeclarationKind;
using commands::DeclarationRef;

const lang::ClassKind kKinds[] = {lang::ClassKind::Atomic, lang::ClassKind::Continuous,
                                  lang::ClassKind::Composite};

struct FieldRow {
    ClassField field;
    const char *label;
    const char *tip;
};

const FieldRow kRows[] = {
    {ClassField::Params, "Params", "Formal parameters: effecteur ou mode"},
    {ClassField::Duration, "Duration", "MIN MAX in seconds; MAX may be inf"},
    {ClassField::Mode, "Mode", "auto, semi or manual"},
    {ClassField::Primitive, "Primitive", "NAME (ARG EXPR) ...: move (effector effecteur)"},
    {ClassField::Pre, "Preconditions", "Expressions that must all hold: (free effecteur)"},
    {ClassField::Rules, "Rules", "(rule NAME (when EXPR) (then EFFECT ...)) ..."},
    {ClassField::Effects, "Effects", "(add FACT) (del FACT) (set *path EXPR) ..."},
};

} // namespace

ClassLibraryDock::ClassLibraryDock(PlanDocument *document, QWidget *parent)
    : QDockWidget(tr("Class Library"), parent)
    , m_document(document)
    , m_list(new QListWidget)
    , m_kind(new QComboBox)
    , m_openBody(new QPushButton(tr("Open Body")))
    , m_message(new QLabel) {
    setObjectName(QStringLiteral("classLibraryDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(2, 2, 2, 2);
    m_list->setObjectName(QStringLiteral("classList"));
    m_list->setToolTip(tr("The plan's action classes: select one to edit its fields"));
    layout->addWidget(m_list);

    // Two rows of two: the dock shares the narrow left column with the palette.
    auto *buttons = new QGridLayout;
    auto *create = new QPushButton(tr("New…"));
    create->setToolTip(tr("Declare a new class"));
    auto *rename = new QPushButton(tr("Rename…"));
    rename->setToolTip(tr("Rename the class and the instances' class"));
    auto *remove = new QPushButton(tr("Delete"));
    remove->setToolTip(tr("Delete the class (refused while an action uses it)"));
    m_openBody->setObjectName(QStringLiteral("openBodyButton"));
    m_openBody->setToolTip(tr("Edit the composite class's body in its own tab"));
    buttons->addWidget(create, 0, 0);
    buttons->addWidget(rename, 0, 1);
    buttons->addWidget(remove, 1, 0);
    buttons->addWidget(m_openBody, 1, 1);
    layout->addLayout(buttons);

    auto *form = new QFormLayout;
    // Each label above its field: in the narrow left column a field beside its label
    // showed a dozen characters of its clause (issue 18); under it, the column's width.
    form->setRowWrapPolicy(QFormLayout::WrapAllRows);
    m_kind->setObjectName(QStringLiteral("classKindCombo"));
    m_kind->setToolTip(tr("The class's kind: atomic, continuous or composite"));
    for (lang::ClassKind kind : kKinds)
        m_kind->addItem(QString::fromLatin1(lang::classKindName(kind)));
    form->addRow(tr("Kind"), m_kind);
    for (const FieldRow &row : kRows) {
        auto *edit = new QLineEdit;
        edit->setObjectName(QStringLiteral("classField_") + QString::fromLatin1(row.label));
        edit->setToolTip(tr(row.tip));
        form->addRow(tr(row.label), edit);
        m_fields[row.field] = edit;
        connect(edit, &QLineEdit::editingFinished, this,
                [this, field = row.field] { applyField(field); });
    }
    layout->addLayout(form);
    m_message->setObjectName(QStringLiteral("classMessage"));
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #b00020"));
    layout->addWidget(m_message);
    m_message->hide();
    layout->addStretch();
    // Scrolled when the window is short: its fields must not make the window taller than
    // a 1280x720 screen (issue 18).
    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(content);
    setWidget(scroll);

    connect(create, &QPushButton::clicked, this, &ClassLibraryDock::createInteractively);
    connect(rename, &QPushButton::clicked, this, &ClassLibraryDock::renameInteractively);
    connect(remove, &QPushButton::clicked, this, [this] { removeClass(selectedClass()); });
    connect(m_openBody, &QPushButton::clicked, this,
            [this] { emit bodyRequested(selectedClass()); });
    connect(m_list, &QListWidget::currentRowChanged, this, &ClassLibraryDock::showSelected);
    connect(m_list, &QListWidget::itemDoubleClicked, this,
            [this] { emit bodyRequested(selectedClass()); });
    connect(m_kind, &QComboBox::activated, this, [this] { applyField(ClassField::Kind); });
    connect(m_document, &PlanDocument::edited, this, [this](const DocumentChange &change) {
        if (change.mayChangeDeclarations())
            reload();
    });
    reload();
}

QLineEdit *ClassLibraryDock::fieldEdit(ClassField field) const {
    const auto it = m_fields.find(field);
    return it == m_fields.end() ? nullptr : it->second;
}

QString ClassLibraryDock::message() const {
    return m_message->text();
}

QString ClassLibraryDock::selectedClass() const {
    const QListWidgetItem *item = m_list->currentItem();
    return item ? item->data(Qt::UserRole).toString() : QString();
}

void ClassLibraryDock::selectClass(const QString &name) {
    for (int i = 0; i < m_list->count(); ++i)
        if (m_list->item(i)->data(Qt::UserRole).toString() == name)
            m_list->setCurrentRow(i);
}

void ClassLibraryDock::reload() {
    const QString selected = selectedClass();
    const QSignalBlocker blocker(m_list);
    m_list->clear();
    for (const lang::ClassDecl &cls : m_document->program().classes) {
        const QString name = QString::fromStdString(cls.name.text);
        auto *item = new QListWidgetItem(
            cls.kind ? tr("%1 (%2)").arg(name, QString::fromLatin1(lang::classKindName(*cls.kind)))
                     : name,
            m_list);
        item->setData(Qt::UserRole, name);
        if (name == selected)
            m_list->setCurrentItem(item);
    }
    if (!m_list->currentItem() && m_list->count() > 0)
        m_list->setCurrentRow(0);
    showSelected();
}

void ClassLibraryDock::showSelected() {
    const lang::ClassDecl *cls = m_document->program().findClass(selectedClass().toStdString());
    for (auto &[field, edit] : m_fields) {
        edit->setEnabled(cls != nullptr);
        edit->setText(cls ? QString::fromStdString(classFieldText(*cls, field)) : QString());
        edit->setCursorPosition(0);
    }
    m_kind->setEnabled(cls != nullptr);
    if (cls && cls->kind)
        m_kind->setCurrentText(QString::fromLatin1(lang::classKindName(*cls->kind)));
    m_openBody->setEnabled(cls && cls->kind == lang::ClassKind::Composite && cls->body);
}

Status ClassLibraryDock::report(Status status) {
    m_message->setText(status.ok() ? QString() : QString::fromStdString(status.error()));
    m_message->setVisible(!status.ok()); // no room taken while there is nothing to say
    return status;
}

void ClassLibraryDock::applyField(ClassField field) {
    const QString name = selectedClass();
    const lang::ClassDecl *cls = m_document->program().findClass(name.toStdString());
    if (!cls)
        return;
    const QString text =
        field == ClassField::Kind ? m_kind->currentText() : fieldEdit(field)->text();
    // editingFinished also fires when the focus merely leaves an unchanged field.
    if (text.trimmed().toStdString() == classFieldText(*cls, field))
        return;
    setField(name, field, text);
}

Status ClassLibraryDock::createClass(const QString &name, lang::ClassKind kind) {
    if (Status free =
            commands::canAdd(m_document->program(), DeclarationKind::Class, {}, name.toStdString());
        !free.ok())
        return report(free);
    m_document->undoStack()->push(new commands::AddDeclarationCommand(
        m_document, DeclarationKind::Class, {}, newClassFragment(name.toStdString(), kind)));
    selectClass(name);
    return report(succeeded());
}

Status ClassLibraryDock::renameClass(const QString &name, const QString &newName) {
    const DeclarationRef ref{DeclarationKind::Class, {}, name.toStdString()};
    if (Status ok = commands::canRename(m_document->program(), ref, newName.toStdString());
        !ok.ok())
        return report(ok);
    m_document->undoStack()->push(
        new commands::RenameDeclarationCommand(m_document, ref, newName.toStdString()));
    selectClass(newName);
    return report(succeeded());
}

Status ClassLibraryDock::removeClass(const QString &name) {
    const DeclarationRef ref{DeclarationKind::Class, {}, name.toStdString()};
    if (Status ok = commands::canRemove(m_document->program(), ref); !ok.ok())
        return report(ok);
    m_document->undoStack()->push(new commands::RemoveDeclarationCommand(m_document, ref));
    return report(succeeded());
}

Status ClassLibraryDock::setField(const QString &className, ClassField field, const QString &text) {
    const lang::ClassDecl *cls = m_document->program().findClass(className.toStdString());
    if (!cls)
        return report(Status::failure("there is no class '" + className.toStdString() + "'"));
    Result<lang::ClassDecl> edited = withClassField(*cls, field, text.toStdString());
    if (!edited.ok())
        return report(Status::failure(edited.error()));
    lang::Program fragment;
    fragment.classes.push_back(std::move(edited).value());
    m_document->undoStack()->push(new commands::ReplaceDeclarationCommand(
        m_document, DeclarationRef{DeclarationKind::Class, {}, className.toStdString()},
        std::move(fragment)));
    return report(succeeded());
}

void ClassLibraryDock::createInteractively() {
    bool accepted = false;
    const QString name = QInputDialog::getText(this, tr("New Class"), tr("Name:"),
                                               QLineEdit::Normal, QString(), &accepted);
    if (!accepted || name.isEmpty())
        return;
    QStringList kinds;
    for (lang::ClassKind kind : kKinds)
        kinds << QString::fromLatin1(lang::classKindName(kind));
    const QString kind =
        QInputDialog::getItem(this, tr("New Class"), tr("Kind:"), kinds, 0, false, &accepted);
    if (accepted)
        createClass(name, kKinds[std::max<qsizetype>(0, kinds.indexOf(kind))]);
}

void ClassLibraryDock::renameInteractively() {
    const QString name = selectedClass();
    if (name.isEmpty())
        return;
    bool accepted = false;
    const QString newName = QInputDialog::getText(this, tr("Rename Class"), tr("New name:"),
                                                  QLineEdit::Normal, name, &accepted);
    if (accepted && newName != name)
        renameClass(name, newName);
}

} // namespace yalta::editor
