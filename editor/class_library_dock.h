#pragma once

#include "editor/class_field_text.h"
#include "util/result.h"

#include <QDockWidget>
#include <map>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace yalta::editor {

class PlanDocument;

// The class library (gui.md §2): the plan's action classes, to create, rename, delete
// (refused while an instance uses the class) and edit field by field (kind, params,
// duration, mode, primitive, preconditions, rules, effects). Each edit is one command on
// the document's undo stack; a field whose text does not parse is refused with the
// parser's message and changes nothing. "Open Body" (or double-clicking a composite
// class) asks for the class's body tab.
class ClassLibraryDock : public QDockWidget {
    Q_OBJECT

public:
    explicit ClassLibraryDock(PlanDocument *document, QWidget *parent = nullptr);

    Status createClass(const QString &name, lang::ClassKind kind);
    Status renameClass(const QString &name, const QString &newName);
    Status removeClass(const QString &name);
    Status setField(const QString &className, ClassField field, const QString &text);

    // Shows that class in the form.
    void selectClass(const QString &name);
    QString selectedClass() const;
    QListWidget *classList() const { return m_list; }
    QLineEdit *fieldEdit(ClassField field) const;
    QComboBox *kindCombo() const { return m_kind; }
    // The reason the last edit was refused, or empty.
    QString message() const;

signals:
    void bodyRequested(const QString &className);

private:
    void reload();
    void showSelected();
    Status report(Status status);
    void applyField(ClassField field);
    void createInteractively();
    void renameInteractively();

    PlanDocument *m_document;
    QListWidget *m_list;
    QComboBox *m_kind;
    std::map<ClassField, QLineEdit *> m_fields;
    QPushButton *m_openBody;
    QLabel *m_message;
};

} // namespace yalta::editor
