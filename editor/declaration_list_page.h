#pragma once

#include "editor/commands/declaration_ref.h"
#include "util/result.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QListWidget;

namespace yalta::editor {

class PlanDocument;

// One kind of declaration (relations, events, conditions, plan-wide rules, or the action
// instances or sync graphs of the plan or of a composite class) as a list of their
// canonical texts, with Add, Edit, Rename and Remove. Each is one command on the
// document's undo stack; a refused edit (a bad text, a name taken, a declaration still in
// use) changes nothing and the page says why. An edit typed without comments keeps the
// declaration's (ReplaceDeclarationCommand). The dialogs call the same public functions
// the tests do.
class DeclarationListPage : public QWidget {
    Q_OBJECT

public:
    DeclarationListPage(PlanDocument *document,
                        commands::DeclarationKind kind,
                        QWidget *parent = nullptr);

    // The declaration's whole text, `(condition c1 (at bras1 RDV))`.
    Status add(const QString &text);
    // A new text for the declaration, with the same name.
    Status edit(const QString &name, const QString &text);
    Status rename(const QString &name, const QString &newName);
    Status remove(const QString &name);

    commands::DeclarationKind kind() const { return m_kind; }

    // Instances and sync graphs only: the scope listed, empty for the plan's, else a
    // composite class.
    void setScope(const QString &className);
    QString scope() const;

    QListWidget *list() const { return m_list; }
    // The reason the last edit was refused, or empty.
    QString message() const;

private:
    void reload();
    Status report(Status status);
    QString selectedName() const;
    void addInteractively();
    void editInteractively();
    void renameInteractively();

    PlanDocument *m_document;
    commands::DeclarationKind m_kind;
    QComboBox *m_scope = nullptr;
    QListWidget *m_list;
    QLabel *m_message;
};

} // namespace yalta::editor
