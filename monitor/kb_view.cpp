#include "monitor/kb_view.h"

#include "kb/knowledge_base.h"
#include "monitor/exact_value_delegate.h"
#include "monitor/run_session.h"
#include "monitor/value_texts.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace yalta::monitor {

namespace {

constexpr int kPathRole = Qt::UserRole;    // a value row's path
constexpr int kKeyRole = Qt::UserRole + 1; // what the expansion is remembered by

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

QTreeWidgetItem *section(QTreeWidget *tree, const QString &title, const QString &key) {
    auto *item = new QTreeWidgetItem(tree, {title});
    item->setData(0, kKeyRole, key);
    QFont bold = item->font(0);
    bold.setBold(true);
    item->setFont(0, bold);
    return item;
}

// A small form of line edits; the texts typed, or an empty list when cancelled.
QStringList askTexts(QWidget *parent,
                     const QString &title,
                     const QStringList &labels,
                     const QStringList &hints) {
    QDialog dialog(parent);
    dialog.setWindowTitle(title);
    auto *form = new QFormLayout(&dialog);
    std::vector<QLineEdit *> edits;
    for (int i = 0; i < labels.size(); ++i) {
        auto *edit = new QLineEdit(&dialog);
        edit->setPlaceholderText(hints.value(i));
        form->addRow(labels[i], edit);
        edits.push_back(edit);
    }
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return {};
    QStringList texts;
    for (QLineEdit *edit : edits)
        texts << edit->text().trimmed();
    return texts;
}

} // namespace

KbView::KbView(RunSession *session, QWidget *parent)
    : QDockWidget(tr("Knowledge base"), parent)
    , m_session(session)
    , m_tree(new QTreeWidget(this))
    , m_feedback(new QLabel(this)) {
    setObjectName(QStringLiteral("kbDock"));
    m_tree->setObjectName(QStringLiteral("kbTree"));
    m_tree->setHeaderLabels({tr("Name"), tr("Value")});
    m_tree->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_tree->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_tree->setItemDelegateForColumn(1, new ExactValueDelegate(m_tree));
    m_tree->setToolTip(tr("Double-click a value to change it; type it as the language writes it: "
                          "0.3, true, \"male\", (vec 0.5 0 0)"));
    m_feedback->setObjectName(QStringLiteral("kbFeedback"));
    m_feedback->setWordWrap(true);

    auto *buttons = new QHBoxLayout;
    auto button = [&](const QString &name, const QString &text, const QString &tip, auto slot) {
        auto *b = new QPushButton(text, this);
        b->setObjectName(name);
        b->setToolTip(tip);
        buttons->addWidget(b);
        connect(b, &QPushButton::clicked, this, slot);
    };
    button(QStringLiteral("kbNewClass"), tr("Class…"), tr("Create a class of objects"),
           &KbView::askClass);
    button(QStringLiteral("kbNewInstance"), tr("Instance…"),
           tr("Create an object of a class, optionally inside a container"), &KbView::askInstance);
    button(QStringLiteral("kbAddFact"), tr("Fact…"), tr("Add a fact such as (free \"bras1\")"),
           [this] { askFact(true); });
    button(QStringLiteral("kbRemoveFact"), tr("Remove fact"),
           tr("Remove the selected fact, or one typed"), [this] { askFact(false); });
    button(QStringLiteral("kbAddStock"), tr("Stock…"),
           tr("Put new objects of a class into a container (a stock)"), &KbView::askStock);
    buttons->addStretch();

    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(buttons);
    layout->addWidget(m_tree);
    layout->addWidget(m_feedback);
    setWidget(content);

    m_refresh.setSingleShot(true);
    m_refresh.setInterval(kRefreshMs);
    connect(&m_refresh, &QTimer::timeout, this, &KbView::refreshNow);
    connect(m_tree, &QTreeWidget::itemChanged, this, &KbView::cellEdited);
    m_session->kb().addObserver(this);
    rebuild();
    m_tree->expandAll();
}

KbView::~KbView() {
    m_session->kb().removeObserver(this);
}

QTreeWidgetItem *KbView::valueItem(const std::string &path) const {
    auto it = m_values.find(path);
    return it == m_values.end() ? nullptr : it->second;
}

QTreeWidgetItem *KbView::factItem(const std::string &factText) const {
    auto it = m_facts.find(factText);
    return it == m_facts.end() ? nullptr : it->second;
}

void KbView::changed(const kb::Change &change) {
    // Called for every change, the world's ticks too: only note it here.
    if (change.kind == kb::ChangeKind::SetValue && m_values.count(change.subject))
        m_dirty.insert(change.subject);
    else if (change.kind == kb::ChangeKind::AddFact || change.kind == kb::ChangeKind::DelFact)
        m_factsChanged = true;
    else
        m_rebuild = true;
    if (!m_refresh.isActive())
        m_refresh.start();
}

void KbView::refreshNow() {
    m_refresh.stop();
    if (m_rebuild) {
        rebuild();
    } else {
        m_filling = true;
        for (const std::string &path : m_dirty)
            if (QTreeWidgetItem *item = valueItem(path))
                showValue(item, path);
        if (m_factsChanged)
            fillFacts();
        m_filling = false;
    }
    m_dirty.clear();
    m_factsChanged = false;
}

void KbView::rebuild() {
    std::set<QString> collapsed;
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        if ((*it)->childCount() > 0 && !(*it)->isExpanded())
            collapsed.insert((*it)->data(0, kKeyRole).toString());
    const bool first = m_tree->topLevelItemCount() == 0;
    m_filling = true;
    m_tree->clear();
    m_values.clear();
    m_facts.clear();
    const kb::KnowledgeBase &kb = m_session->kb();

    QTreeWidgetItem *objects = section(m_tree, tr("Objects"), QStringLiteral("section:objects"));
    for (const std::string &name : kb.objectNames())
        if (kb.findObject(name)->container.empty())
            addObject(objects, name);

    QTreeWidgetItem *classes = section(m_tree, tr("Classes"), QStringLiteral("section:classes"));
    for (const auto &[name, def] : kb.classes()) {
        auto *item = new QTreeWidgetItem(
            classes,
            {qs(name), def.parent.empty() ? QString() : tr("is a %1").arg(qs(def.parent))});
        item->setData(0, kKeyRole, QStringLiteral("class:") + qs(name));
        for (const auto &[attr, value] : def.defaults)
            new QTreeWidgetItem(item, {qs(attr), readableValueText(value)});
    }

    m_factsRoot = section(m_tree, tr("Facts"), QStringLiteral("section:facts"));
    fillFacts();

    QTreeWidgetItem *variables =
        section(m_tree, tr("Variables"), QStringLiteral("section:variables"));
    for (const auto &[name, value] : kb.variables())
        addValueRow(variables, name, name, false);

    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        if ((*it)->childCount() > 0)
            (*it)->setExpanded(first || !collapsed.count((*it)->data(0, kKeyRole).toString()));
    m_filling = false;
    m_rebuild = false;
}

void KbView::fillFacts() {
    qDeleteAll(m_factsRoot->takeChildren());
    m_facts.clear();
    for (const auto &[key, fact] : m_session->kb().facts()) {
        const std::string text = kb::factText(fact);
        m_facts[text] = new QTreeWidgetItem(m_factsRoot, {qs(text)});
    }
}

void KbView::addObject(QTreeWidgetItem *parent, const std::string &name) {
    const kb::KnowledgeBase &kb = m_session->kb();
    const kb::ObjectDef *object = kb.findObject(name);
    auto *item = new QTreeWidgetItem(parent, {qs(name), qs(object->className)});
    item->setData(0, kKeyRole, QStringLiteral("object:") + qs(name));
    item->setToolTip(0, tr("%1, an instance of %2").arg(qs(name), qs(object->className)));
    for (const auto &[attr, value] : object->values)
        addValueRow(item, attr, name + "." + attr, false);
    // What the class chain gives and the object does not override, nearest class first.
    std::set<std::string> shown;
    for (const auto &[attr, value] : object->values)
        shown.insert(attr);
    for (const kb::ClassDef *c = kb.findClass(object->className); c; c = kb.findClass(c->parent))
        for (const auto &[attr, value] : c->defaults)
            if (shown.insert(attr).second)
                addValueRow(item, attr, name + "." + attr, true);
    for (const std::string &child : object->contains)
        addObject(item, child);
}

QTreeWidgetItem *KbView::addValueRow(QTreeWidgetItem *parent,
                                     const std::string &label,
                                     const std::string &path,
                                     bool inherited) {
    auto *item = new QTreeWidgetItem(parent, {qs(label)});
    item->setData(1, kPathRole, qs(path));
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    if (inherited) {
        item->setForeground(0, m_tree->palette().brush(QPalette::Disabled, QPalette::Text));
        item->setToolTip(0, tr("Given by the class; changing it sets the object's own value"));
    }
    m_values[path] = item;
    showValue(item, path);
    return item;
}

void KbView::showValue(QTreeWidgetItem *item, const std::string &path) {
    std::optional<expr::Value> value = m_session->kb().read(path);
    const QString exact = value ? exactValueText(*value) : QString();
    item->setText(1, value ? readableValueText(*value) : QString());
    item->setData(1, ExactValueDelegate::kExactRole, exact);
    item->setToolTip(1, exact);
}

void KbView::cellEdited(QTreeWidgetItem *item, int column) {
    if (m_filling || column != 1)
        return;
    const std::string path = item->data(1, kPathRole).toString().toStdString();
    if (path.empty())
        return;
    const QString text = item->text(1);
    const bool unchanged = text == item->data(1, ExactValueDelegate::kExactRole).toString();
    // The row shows the KB's value again, changed or not; the refresh would do it later.
    m_filling = true;
    showValue(item, path);
    m_filling = false;
    if (!unchanged) // an editor closed on the exact text it opened with is no edit
        setValue(path, text);
}

Status KbView::report(const Status &status, const QString &done) {
    if (status.ok()) {
        m_feedback->setText(done);
        m_feedback->setStyleSheet(QString());
    } else {
        m_feedback->setText(tr("Refused: %1").arg(qs(status.error())));
        m_feedback->setStyleSheet(QStringLiteral("color: #b00020"));
    }
    refreshNow();
    return status;
}

Status KbView::setValue(const std::string &path, const QString &text) {
    return report(m_session->kbEdits().setValueText(path, text.toStdString()),
                  tr("%1 = %2").arg(qs(path), text));
}

Status KbView::createClass(const QString &name, const QString &parent) {
    return report(m_session->kbEdits().defineClass(name.toStdString(), parent.toStdString()),
                  tr("Class %1 created").arg(name));
}

Status
KbView::createInstance(const QString &name, const QString &className, const QString &container) {
    return report(m_session->kbEdits().createInstance(name.toStdString(), className.toStdString(),
                                                      container.toStdString()),
                  tr("%1 created").arg(name));
}

Status KbView::addFact(const QString &text) {
    return report(m_session->kbEdits().addFactText(text.toStdString()), tr("Added %1").arg(text));
}

Status KbView::removeFact(const QString &text) {
    return report(m_session->kbEdits().removeFactText(text.toStdString()),
                  tr("Removed %1").arg(text));
}

Status KbView::addStock(const QString &stock, const QString &className, int count) {
    Result<std::vector<std::string>> added =
        m_session->kbEdits().addStock(stock.toStdString(), className.toStdString(), count);
    QStringList names;
    if (added)
        for (const std::string &n : added.value())
            names << qs(n);
    return report(added ? succeeded() : Status::failure(added.error()),
                  tr("Into %1: %2").arg(stock, names.join(QStringLiteral(", "))));
}

void KbView::askClass() {
    const QStringList t = askTexts(this, tr("New class"), {tr("Name"), tr("Parent class")},
                                   {tr("connector"), tr("none")});
    if (!t.isEmpty())
        createClass(t[0], t[1]);
}

void KbView::askInstance() {
    const QStringList t =
        askTexts(this, tr("New instance"), {tr("Name"), tr("Class"), tr("Inside")},
                 {tr("male2"), tr("connector"), tr("table (or none)")});
    if (!t.isEmpty())
        createInstance(t[0], t[1], t[2]);
}

void KbView::askFact(bool add) {
    QString selected;
    for (const auto &[text, item] : m_facts)
        if (item->isSelected())
            selected = qs(text);
    if (!add && !selected.isEmpty()) {
        removeFact(selected);
        return;
    }
    const QStringList t = askTexts(this, add ? tr("Add a fact") : tr("Remove a fact"), {tr("Fact")},
                                   {QStringLiteral("(free \"bras1\")")});
    if (t.isEmpty())
        return;
    if (add)
        addFact(t[0]);
    else
        removeFact(t[0]);
}

void KbView::askStock() {
    const QStringList t = askTexts(this, tr("Add stock"), {tr("Stock"), tr("Class"), tr("Count")},
                                   {tr("table"), tr("connector"), QStringLiteral("1")});
    if (t.isEmpty())
        return;
    bool ok = false;
    const int count = t[2].isEmpty() ? 1 : t[2].toInt(&ok);
    if (!t[2].isEmpty() && !ok) {
        report(Status::failure("the count must be a whole number"), {});
        return;
    }
    addStock(t[0], t[1], count);
}

} // namespace yalta::monitor
