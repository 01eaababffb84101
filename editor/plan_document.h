#pragma once

#include "lang/diagnostic.h"
#include "lang/program.h"
#include "util/result.h"

#include <QObject>
#include <QString>
#include <string>

namespace yalta::editor {

// The plan being edited: the file it came from, its text, the Program parsed from it and
// the diagnostics of the parser and checker. Owned by the main window; the panels hold a
// pointer to it, read it, and refresh when it emits changed(). When the syntax is OK the
// document's text is the canonical text of its program (language.md §6) and the
// diagnostics are those of that text, so that every line and column they give points into
// the text the user sees; otherwise the text is the file's, unchanged.
class PlanDocument : public QObject {
    Q_OBJECT

public:
    explicit PlanDocument(QObject *parent = nullptr);

    // Reads and analyses the file. On failure (unreadable, too large) the document is left
    // as it was, nothing is emitted, and the error says why.
    Status load(const QString &path);

    const QString &filePath() const { return m_filePath; }
    QString displayName() const;                               // the file's name, or "untitled"
    const std::string &fileText() const { return m_fileText; } // as read from the file
    const std::string &text() const { return m_text; }         // what the text view shows
    const lang::Program &program() const { return m_program; }
    const lang::Diagnostics &diagnostics() const { return m_diagnostics; } // places in text()
    bool syntaxOk() const { return m_syntaxOk; }
    int errorCount() const;
    int warningCount() const;

signals:
    void changed();

private:
    QString m_filePath;
    std::string m_fileText;
    std::string m_text;
    lang::Program m_program;
    lang::Diagnostics m_diagnostics;
    bool m_syntaxOk = true;
};

} // namespace yalta::editor
