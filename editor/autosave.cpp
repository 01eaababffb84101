#include "editor/autosave.h"

#include "editor/commands/replace_text_command.h"
#include "editor/plan_document.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

namespace yalta::editor {

namespace {

constexpr int kDefaultInterval = 3000;

} // namespace

Autosave::Autosave(PlanDocument *document, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_timer(new QTimer(this))
    , m_directory(QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
                      .filePath(QStringLiteral("autosave"))) {
    m_timer->setSingleShot(true);
    m_timer->setInterval(kDefaultInterval);
    connect(m_timer, &QTimer::timeout, this, &Autosave::timeout);
    QUndoStack *stack = m_document->undoStack();
    connect(stack, &QUndoStack::indexChanged, this, &Autosave::stackChanged);
    // A dying document clears its undo stack, which is no undo: a window destroyed
    // without a clean close must leave its copy for the next start.
    connect(m_document, &QObject::destroyed, this, [this, stack] { stack->disconnect(this); });
    connect(m_document, &PlanDocument::saved, this, &Autosave::discard);
}

void Autosave::setDirectory(const QString &directory) {
    m_directory = directory;
}

int Autosave::interval() const {
    return m_timer->interval();
}

void Autosave::setInterval(int milliseconds) {
    m_timer->setInterval(milliseconds);
}

QString Autosave::copyPath() const {
    const QString file = m_document->filePath();
    if (file.isEmpty())
        return QDir(m_directory).filePath(QStringLiteral("untitled.yalta"));
    // The file's name keeps the copy recognisable; the hash of its path tells apart two
    // plans of the same name in different folders.
    const QByteArray hash =
        QCryptographicHash::hash(file.toUtf8(), QCryptographicHash::Sha1).toHex().left(12);
    return QDir(m_directory)
        .filePath(QFileInfo(file).completeBaseName() + QLatin1Char('-') + QString::fromLatin1(hash)
                  + QStringLiteral(".yalta"));
}

bool Autosave::writeNow(QString *error) {
    const QString path = copyPath();
    QString why;
    if (!QDir().mkpath(m_directory)) {
        why = tr("cannot make the folder '%1'").arg(m_directory);
    } else {
        QSaveFile file(path);
        const std::string &text = m_document->text();
        const auto size = static_cast<qint64>(text.size());
        if (!file.open(QIODevice::WriteOnly) || file.write(text.data(), size) != size
            || !file.commit())
            why = tr("cannot write '%1': %2").arg(path, file.errorString());
    }
    if (!why.isEmpty()) {
        if (error)
            *error = why;
        emit failed(why);
        return false;
    }
    if (!m_written.isEmpty() && m_written != path)
        QFile::remove(m_written); // the document was saved under another name meanwhile
    m_written = path;
    emit written(path);
    return true;
}

void Autosave::discard() {
    m_timer->stop();
    QFile::remove(copyPath());
    if (!m_written.isEmpty())
        QFile::remove(m_written);
    m_written.clear();
}

bool Autosave::offerRecovery(const Prompt &prompt) {
    QFile file(copyPath());
    if (!prompt || !file.exists() || !file.open(QIODevice::ReadOnly))
        return false;
    const QByteArray copy = file.readAll();
    file.close();
    const std::string text(copy.constData(), static_cast<std::size_t>(copy.size()));
    if (text == m_document->text()) {
        discard(); // nothing was lost
        return false;
    }
    if (!prompt(m_document->displayName())) {
        discard();
        return false;
    }
    m_document->undoStack()->push(
        new commands::ReplaceTextCommand(m_document, text, tr("Recover Autosaved Text")));
    return true;
}

// The undo stack, not the document's edited(), says when the state changed: a command
// edits the document before the stack counts it. Back at the saved state (undone, or a
// file loaded) a copy this session wrote has nothing left to recover; a copy found on
// disk waits for offerRecovery().
void Autosave::stackChanged() {
    if (!m_document->undoStack()->isClean()) {
        m_timer->start();
        return;
    }
    m_timer->stop();
    if (!m_written.isEmpty())
        QFile::remove(m_written);
    m_written.clear();
}

void Autosave::timeout() {
    if (m_document->isModified())
        writeNow();
}

} // namespace yalta::editor
