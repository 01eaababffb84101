#include "editor/diagnostics_dock.h"

#include "editor/plan_document.h"

#include <QListWidget>
#include <QStyle>
#include <algorithm>

namespace yalta::editor {

namespace {

constexpr int LineRole = Qt::UserRole;
constexpr int ColumnRole = Qt::UserRole + 1;

} // namespace

DiagnosticsDock::DiagnosticsDock(PlanDocument *document, QWidget *parent)
    : QDockWidget(tr("Diagnostics"), parent)
    , m_document(document)
    , m_list(new QListWidget(this)) {
    setObjectName(QStringLiteral("diagnosticsDock"));
    m_list->setObjectName(QStringLiteral("diagnosticsList"));
    m_list->setUniformItemSizes(true);
    m_list->setToolTip(tr("Errors and warnings of the plan; click one to go to its place"));
    setWidget(m_list);

    connect(m_document, &PlanDocument::changed, this, &DiagnosticsDock::reload);
    connect(m_list, &QListWidget::itemClicked, this, &DiagnosticsDock::activate);
    connect(m_list, &QListWidget::itemActivated, this, &DiagnosticsDock::activate);
    reload();
}

void DiagnosticsDock::reload() {
    m_list->clear();
    const QIcon errorIcon = style()->standardIcon(QStyle::SP_MessageBoxCritical);
    const QIcon warningIcon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    const std::string fileName = m_document->displayName().toStdString();
    const lang::Diagnostics &all = m_document->diagnostics();
    // Garbage can give tens of thousands: the first ones say what is wrong (issue 18).
    const std::size_t shown = std::min(all.size(), kShownDiagnostics);
    for (std::size_t i = 0; i < shown; ++i) {
        const lang::Diagnostic &diagnostic = all[i];
        const bool error = diagnostic.severity == lang::Severity::Error;
        auto *item = new QListWidgetItem(
            error ? errorIcon : warningIcon,
            QStringLiteral("%1:%2: %3: %4")
                .arg(diagnostic.pos.line)
                .arg(diagnostic.pos.column)
                .arg(error ? QStringLiteral("error") : QStringLiteral("warning"),
                     QString::fromStdString(diagnostic.message)),
            m_list);
        item->setToolTip(QString::fromStdString(lang::formatDiagnostic(fileName, diagnostic)));
        item->setData(LineRole, diagnostic.pos.line);
        item->setData(ColumnRole, diagnostic.pos.column);
    }
    if (all.size() > shown) {
        auto *more = new QListWidgetItem(
            tr("… and %1 more diagnostics (fix the first ones, or run yalta check)")
                .arg(all.size() - shown),
            m_list);
        more->setData(LineRole, 0);
        more->setFlags(Qt::ItemIsEnabled);
    }
}

void DiagnosticsDock::activate(QListWidgetItem *item) {
    const int line = item->data(LineRole).toInt();
    if (line > 0) // a diagnostic with no place (e.g. "no plan") has nowhere to go
        emit diagnosticActivated(line, item->data(ColumnRole).toInt());
}

} // namespace yalta::editor
