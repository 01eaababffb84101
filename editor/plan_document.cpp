#include "editor/plan_document.h"

#include "lang/analysis.h"
#include "lang/printer.h"
#include "util/files.h"

#include <QFile>
#include <QFileInfo>
#include <algorithm>

namespace yalta::editor {

PlanDocument::PlanDocument(QObject *parent)
    : QObject(parent) {}

Status PlanDocument::load(const QString &path) {
    Result<std::string> read = readFile(QFile::encodeName(path).toStdString());
    if (!read.ok())
        return Status::failure(read.error());

    std::string fileText = std::move(read).value();
    lang::Analysis analysis = lang::analyze(fileText);
    std::string text = fileText;
    if (analysis.syntaxOk) {
        std::string canonical = lang::print(analysis.program);
        if (canonical != fileText) {
            // The printer moves text around: analyse what is shown so that diagnostics
            // and node places point into it. Should the canonical text not parse (a
            // printer bug), the file's own text and places are the honest fallback.
            lang::Analysis shown = lang::analyze(canonical);
            if (shown.syntaxOk) {
                analysis = std::move(shown);
                text = std::move(canonical);
            }
        }
    }

    m_filePath = QFileInfo(path).absoluteFilePath();
    m_fileText = std::move(fileText);
    m_text = std::move(text);
    m_program = std::move(analysis.program);
    m_diagnostics = std::move(analysis.diagnostics);
    m_syntaxOk = analysis.syntaxOk;
    emit changed();
    return succeeded();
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

int PlanDocument::warningCount() const {
    return static_cast<int>(m_diagnostics.size()) - errorCount();
}

} // namespace yalta::editor
