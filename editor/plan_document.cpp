#include "editor/plan_document.h"

#include "editor/commands/node_path.h"
#include "editor/large_stack_call.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "util/files.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QUndoStack>
#include <algorithm>

namespace yalta::editor {

PlanDocument::PlanDocument(QObject *parent)
    : QObject(parent)
    , m_undoStack(new QUndoStack(this)) {}

Status PlanDocument::load(const QString &path) {
    Result<std::string> read = readFile(QFile::encodeName(path).toStdString());
    if (!read.ok())
        return Status::failure(read.error());

    m_filePath = QFileInfo(path).absoluteFilePath();
    m_fileText = std::move(read).value();
    m_undoStack->clear();
    show(m_fileText);
    return succeeded();
}

void PlanDocument::clear() {
    m_filePath.clear();
    m_fileText.clear();
    m_undoStack->clear();
    show(newPlanText());
}

std::string PlanDocument::newPlanText() {
    return lang::print(lang::analyze("(plan main (params) (seq nothing))").program);
}

void PlanDocument::replaceText(std::string text) {
    show(std::move(text));
}

// Analyses text and shows it: its canonical form when it parses, so that diagnostics and
// node places point into what is shown; should the canonical text not parse (a printer
// bug), the text itself and its places are the honest fallback.
void PlanDocument::show(std::string text) {
    lang::Analysis analysis = onLargeStack([&text] {
        lang::Analysis read = lang::analyze(text);
        if (read.syntaxOk) {
            std::string canonical = lang::print(read.program);
            if (canonical != text) {
                lang::Analysis shown = lang::analyze(canonical);
                if (shown.syntaxOk) {
                    read = std::move(shown);
                    text = std::move(canonical);
                }
            }
        }
        return read;
    });
    m_text = std::move(text);
    m_program = std::move(analysis.program);
    m_diagnostics = std::move(analysis.diagnostics);
    m_syntaxOk = analysis.syntaxOk;
    emit edited(DocumentChange{DocumentChange::Kind::Whole, {}});
    emit changed();
}

Status PlanDocument::save(const QString &path) {
    const QString target = path.isEmpty() ? m_filePath : path;
    if (target.isEmpty())
        return Status::failure("the plan has no file yet: choose one");
    QSaveFile file(target);
    const auto size = static_cast<qint64>(m_text.size());
    if (!file.open(QIODevice::WriteOnly) || file.write(m_text.data(), size) != size
        || !file.commit())
        return Status::failure("cannot write '" + target.toStdString()
                               + "': " + file.errorString().toStdString());
    m_filePath = QFileInfo(target).absoluteFilePath();
    m_fileText = m_text;
    m_undoStack->setClean();
    emit changed();
    emit saved();
    return succeeded();
}

bool PlanDocument::isModified() const {
    return !m_undoStack->isClean();
}

const lang::Node *PlanDocument::findNode(const std::string &id) const {
    return commands::findTermNode(m_program, id);
}

void PlanDocument::applyEdit(const std::function<void(lang::Program &)> &edit,
                             const DocumentChange &change) {
    edit(m_program);
    if (m_program.plan)
        lang::assignIds(m_program.plan->body);
    refresh(onLargeStack([this] { return lang::print(m_program); }));
    emit edited(change);
    emit changed();
}

// Reads the canonical text of an edited program back, as load() does, so that the
// program, its places and its diagnostics all describe the text shown. Should it not
// parse (a printer bug), the edited program is kept with the reader's diagnostics.
void PlanDocument::refresh(std::string text) {
    lang::Analysis analysis = onLargeStack([&text] { return lang::analyze(text); });
    if (analysis.syntaxOk)
        m_program = std::move(analysis.program);
    m_diagnostics = std::move(analysis.diagnostics);
    m_syntaxOk = analysis.syntaxOk;
    m_text = std::move(text);
}

QString PlanDocument::displayName() const {
    return m_filePath.isEmpty() ? tr("untitled") : QFileInfo(m_filePath).fileName();
}

int PlanDocument::errorCount() const {
    return static_cast<int>(
        std::count_if(m_diagnostics.begin(), m_diagnostics.end(), [](const lang::Diagnostic &d) {
            return d.severity == lang::Severity::Error;
        }));
}

std::string PlanDocument::firstError() const {
    auto first =
        std::find_if(m_diagnostics.begin(), m_diagnostics.end(),
                     [](const lang::Diagnostic &d) { return d.severity == lang::Severity::Error; });
    return first == m_diagnostics.end()
               ? std::string()
               : lang::formatDiagnostic(displayName().toStdString(), *first);
}

int PlanDocument::warningCount() const {
    return static_cast<int>(m_diagnostics.size()) - errorCount();
}

} // namespace yalta::editor
