#pragma once

#include <QWidget>

class QAction;
class QLabel;
class QToolButton;

namespace yalta::editor {

class PlanDocument;
class TextView;

// The text view with what editing it needs: Apply Text (Ctrl+Return) re-reads the text
// and, when it has no error, makes it the document's plan in one undoable command;
// with errors the document is left as it is (the diagram keeps the last good plan) and
// the errors are underlined in the text. Revert Text drops the unapplied edits. A notice
// above the text says when there are unapplied edits, when the plan changed elsewhere
// meanwhile, and why an apply was refused. The document must outlive it.
class TextPane : public QWidget {
    Q_OBJECT

public:
    explicit TextPane(PlanDocument *document, QWidget *parent = nullptr);

    TextView *view() const { return m_view; }
    QAction *applyAction() const { return m_applyAction; }
    QAction *revertAction() const { return m_revertAction; }
    // What the notice says; empty when it is hidden.
    QString notice() const;

    // Applies the text; false when it has errors (nothing changed, they are shown).
    bool apply();
    void revert();

private:
    void updateState();
    void setNotice(const QString &text);

    PlanDocument *m_document;
    TextView *m_view;
    QWidget *m_noticeBar;
    QLabel *m_noticeLabel;
    QAction *m_applyAction;
    QAction *m_revertAction;
};

} // namespace yalta::editor
