#include "editor/plan_document.h"

#include "editor/commands/node_path.h"
#include "editor/large_stack_call.h"
#include "editor/term_read_back.h"
#include "lang/analysis.h"
#include "lang/checker.h"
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
    bool canonical = false;
    lang::Analysis analysis = onLargeStack([&text, &canonical] {
        lang::Analysis read = lang::analyze(text);
        if (read.syntaxOk) {
            std::string printed = lang::print(read.program);
            canonical = printed == text;
            if (!canonical) {
                lang::Analysis shown = lang::analyze(printed);
                if (shown.syntaxOk) {
                    read = std::move(shown);
                    text = std::move(printed);
                    canonical = true;
                }
            }
        }
        return read;
    });
    m_canonical = canonical;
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
    m_lastEditReread = !placeTermEdit(change);
    if (m_lastEditReread)
        refresh(onLargeStack([this] { return lang::print(m_program); }));
    emit edited(change);
    emit changed();
}

// An edit of the main plan's term after which reading the printed text again would give
// the program back as it is (readsBackAsItself: the declarations and the rest of the term
// were read from the text before, and print the same): the printer then gives the term's
// places as it prints (printPlacingTerms) and the edited program is checked as it is,
// which is what the reading would have given, without the reading (issue 15, item 4).
// False when it does not apply: the caller reads the text again.
bool PlanDocument::placeTermEdit(const DocumentChange &change) {
    if (change.kind != DocumentChange::Kind::Term || change.mayChangeDeclarations()
        || !m_canonical || !m_syntaxOk || !m_program.plan || m_program.checkpoint)
        return false;
    const std::string &id = change.nodeId;
    const lang::Node *changed = commands::findTermNode(m_program, id);
    const std::size_t dot = id.rfind('.');
    const lang::Node *parent =
        dot == std::string::npos ? nullptr : commands::findTermNode(m_program, id.substr(0, dot));
    const int depth = static_cast<int>(std::count(id.begin(), id.end(), '.'));
    if (!changed || (dot != std::string::npos && !parent))
        return false;
    return onLargeStack([&] {
        if (!readsBackAsItself(*changed, parent, depth))
            return false;
        m_text = lang::printPlacingTerms(m_program);
        m_diagnostics = lang::check(m_program);
        lang::sortByPlace(m_diagnostics);
        return true;
    });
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
    m_canonical = analysis.syntaxOk;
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
