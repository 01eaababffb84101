#pragma once

#include "editor/document_change.h"
#include "lang/diagnostic.h"
#include "lang/program.h"
#include "util/result.h"

#include <QObject>
#include <QString>
#include <functional>
#include <string>

class QUndoStack;

namespace yalta::editor {

// The plan being edited: the file it came from, its text, the Program parsed from it and
// the diagnostics of the parser and checker. Owned by the main window; the panels hold a
// pointer to it, read it, and refresh when it emits changed(). When the syntax is OK the
// document's text is the canonical text of its program (language.md §6) and the
// diagnostics are those of that text, so that every line and column they give points into
// the text the user sees; otherwise the text is the file's, unchanged.
//
// Edits go through the undo stack: each command (editor/commands/) names the nodes it
// changes by their stable ids and calls applyEdit(), after which the document prints the
// canonical text again, re-reads it (so that diagnostics and places point into the new
// text, and ids are those of the new term), and emits edited() then changed(). An edit
// of the main plan's term is not re-read: the printer places the term as it prints and
// the edited program is checked, which gives what the re-reading would (placeTermEdit).
class PlanDocument : public QObject {
    Q_OBJECT

public:
    explicit PlanDocument(QObject *parent = nullptr);

    // Reads and analyses the file. On failure (unreadable, too large) the document is left
    // as it was, nothing is emitted, and the error says why.
    Status load(const QString &path);
    // Writes the document's text to path (its own file when path is empty) atomically
    // (QSaveFile); the document then belongs to that file and is unmodified. On failure
    // nothing changes and the error says why.
    Status save(const QString &path = {});
    // Makes the document a new, untitled plan (newPlanText()) with an empty undo stack.
    void clear();
    // The text of a new document: the smallest valid plan (language.md §2: one plan, a
    // seq holding `nothing`).
    static std::string newPlanText();

    // Replaces the whole text and the program read from it, as load() reads a file but
    // keeping the file and the undo stack: for commands that replace the text (applying
    // the text view, recovering an autosave copy). A text with syntax errors is kept as
    // it is, like such a file.
    void replaceText(std::string text);

    const QString &filePath() const { return m_filePath; }
    QString displayName() const;                               // the file's name, or "untitled"
    const std::string &fileText() const { return m_fileText; } // as read from the file
    const std::string &text() const { return m_text; }         // what the text view shows
    const lang::Program &program() const { return m_program; }
    const lang::Diagnostics &diagnostics() const { return m_diagnostics; } // places in text()
    bool syntaxOk() const { return m_syntaxOk; }
    int errorCount() const;
    // The first error as `yalta check` writes it (`NAME:LINE:COL: error: ...`), or "".
    std::string firstError() const;
    int warningCount() const;

    QUndoStack *undoStack() const { return m_undoStack; }
    // Whether the last edit read its printed text again (placeTermEdit did not apply): for
    // the tests that compare the two ways.
    bool lastEditReread() const { return m_lastEditReread; }
    // Unsaved edits: the undo stack is not at the state of the last load.
    bool isModified() const;

    // The node with this stable id, of the main plan or, as "CLASS:PATH", of a composite
    // class's body (commands/node_path.h); null when there is none.
    const lang::Node *findNode(const std::string &id) const;

    // Changes the program in place, then refreshes text and diagnostics and announces the
    // change. Only commands call it, so that every edit can be undone. The edit must
    // leave a program the printer can write (the checker may still find errors in it).
    void applyEdit(const std::function<void(lang::Program &)> &edit, const DocumentChange &change);

signals:
    void edited(const yalta::editor::DocumentChange &change);
    void changed();
    // The text was written to its file (after changed()).
    void saved();

private:
    void refresh(std::string text);
    void show(std::string text);
    bool placeTermEdit(const DocumentChange &change);

    QUndoStack *m_undoStack;
    QString m_filePath;
    std::string m_fileText;
    std::string m_text;
    lang::Program m_program;
    lang::Diagnostics m_diagnostics;
    bool m_syntaxOk = true;
    // The text is the canonical text of the program and its places are those of reading
    // it: what an edit can be placed from without reading the text again.
    bool m_canonical = false;
    bool m_lastEditReread = false;
};

} // namespace yalta::editor
