#pragma once

#include <QObject>
#include <QString>
#include <functional>

class QTimer;

namespace yalta::editor {

class PlanDocument;

// Keeps a copy of the document's text for crash recovery: a few seconds after the last
// edit (interval()) it writes the text atomically to one file per document in
// directory() (the plan file's absolute path hashed, or `untitled`), and removes that
// copy when the document is saved, when its edits are undone back to the saved state,
// and on a clean close (discard()). A copy still there when the same file is opened again
// was left by a crash: offerRecovery() asks whether to take it. The document must outlive
// it.
class Autosave : public QObject {
    Q_OBJECT

public:
    // Answers whether to recover the copy found for the named document.
    using Prompt = std::function<bool(const QString &documentName)>;

    explicit Autosave(PlanDocument *document, QObject *parent = nullptr);

    // By default QStandardPaths::AppLocalDataLocation's `autosave` folder.
    QString directory() const { return m_directory; }
    void setDirectory(const QString &directory);
    int interval() const;
    void setInterval(int milliseconds);

    // Where the copy of the document's current file (or of an untitled one) goes.
    QString copyPath() const;
    // Writes the copy now; the error says why it could not.
    bool writeNow(QString *error = nullptr);
    // Removes the document's copy: its edits were saved or deliberately dropped.
    void discard();

    // When the document's copy exists and differs from its text, asks prompt: yes makes
    // the copy's text the document's, as one undoable edit (the file stays as it is until
    // saved); no removes the copy. An empty prompt (no one to ask: a screenshot) leaves
    // the copy for later. Returns whether the copy was taken.
    bool offerRecovery(const Prompt &prompt);

signals:
    void written(const QString &path);
    // A write failed (a full disk, a folder that cannot be made).
    void failed(const QString &error);

private:
    void stackChanged();
    void timeout();

    PlanDocument *m_document;
    QTimer *m_timer;
    QString m_directory;
    QString m_written; // the copy last written, removed when the document moves to another
};

} // namespace yalta::editor
