#include "editor/diagnostics_dock.h"

#include "editor/list_rows.h"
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

    connect(m_document, &PlanDocument::edited, this, &DiagnosticsDock::reload);
    connect(m_document, &PlanDocument::saved, this, &DiagnosticsDock::reload); // a new name
    connect(m_list, &QListWidget::itemClicked, this, &DiagnosticsDock::activate);
    connect(m_list, &QListWidget::itemActivated, this, &DiagnosticsDock::activate);
    reload();
}

// A row of the list: the "… and N more" one has no place (line 0) and cannot be chosen.
struct DiagnosticsDock::Row {
    QString text;
    QString toolTip;
    int line = 0;
    int column = 0;
    bool error = false;
    bool more = false;
};

std::vector<DiagnosticsDock::Row> DiagnosticsDock::rows() const {
    std::vector<Row> rows;
    const std::string fileName = m_document->displayName().toStdString();
    const lang::Diagnostics &all = m_document->diagnostics();
    // Garbage can give tens of thousands: the first ones say what is wrong (issue 18).
    const std::size_t shown = std::min(all.size(), kShownDiagnostics);
    for (std::size_t i = 0; i < shown; ++i) {
        const lang::Diagnostic &diagnostic = all[i];
        const bool error = diagnostic.severity == lang::Severity::Error;
        rows.push_back({QStringLiteral("%1:%2: %3: %4")
                            .arg(diagnostic.pos.line)
                            .arg(diagnostic.pos.column)
                            .arg(error ? QStringLiteral("error") : QStringLiteral("warning"),
                                 QString::fromStdString(diagnostic.message)),
                        QString::fromStdString(lang::formatDiagnostic(fileName, diagnostic)),
                        diagnostic.pos.line, diagnostic.pos.column, error, false});
    }
    if (all.size() > shown)
        rows.push_back({tr("… and %1 more diagnostics (fix the first ones, or run yalta check)")
                            .arg(all.size() - shown),
                        {},
                        0,
                        0,
                        false,
                        true});
    return rows;
}

// Every edit checks the plan again, so any edit can change the diagnostics: the list
// compares what it shows with them, and only the rows that differ are made anew.
void DiagnosticsDock::reload() {
    const std::vector<Row> wanted = rows();
    const QIcon errorIcon = style()->standardIcon(QStyle::SP_MessageBoxCritical);
    const QIcon warningIcon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    updateListRows(
        *m_list, static_cast<int>(wanted.size()),
        [&wanted](const QListWidgetItem &item, int row) {
            const Row &r = wanted[static_cast<std::size_t>(row)];
            return item.text() == r.text && item.toolTip() == r.toolTip
                   && item.data(LineRole).toInt() == r.line
                   && item.data(ColumnRole).toInt() == r.column;
        },
        [&](int row) {
            const Row &r = wanted[static_cast<std::size_t>(row)];
            auto *item = r.more ? new QListWidgetItem(r.text)
                                : new QListWidgetItem(r.error ? errorIcon : warningIcon, r.text);
            item->setToolTip(r.toolTip);
            item->setData(LineRole, r.line);
            item->setData(ColumnRole, r.column);
            if (r.more)
                item->setFlags(Qt::ItemIsEnabled);
            return item;
        });
}

void DiagnosticsDock::activate(QListWidgetItem *item) {
    const int line = item->data(LineRole).toInt();
    if (line > 0) // a diagnostic with no place (e.g. "no plan") has nowhere to go
        emit diagnosticActivated(line, item->data(ColumnRole).toInt());
}

} // namespace yalta::editor
