#include "monitor/trace_dock.h"

#include "monitor/run_session.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QTableWidget>
#include <QVBoxLayout>

namespace yalta::monitor {

TraceDock::TraceDock(RunSession *session, QWidget *parent)
    : QDockWidget(tr("Signal trace"), parent)
    , m_table(new QTableWidget(0, 4, this))
    , m_filter(new QLineEdit(this)) {
    setObjectName(QStringLiteral("traceDock"));
    m_table->setObjectName(QStringLiteral("traceTable"));
    m_table->setHorizontalHeaderLabels({tr("Step"), tr("Time"), tr("Dir"), tr("Signal")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_filter->setObjectName(QStringLiteral("traceFilter"));
    m_filter->setPlaceholderText(tr("Filter signals…"));
    m_filter->setClearButtonEnabled(true);
    m_filter->setToolTip(tr("Show only the rows whose signal or direction contains this text"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_filter);
    layout->addWidget(m_table);
    setWidget(content);
    connect(session, &RunSession::signalTraced, this, &TraceDock::add);
    connect(m_filter, &QLineEdit::textChanged, this, &TraceDock::applyFilter);
}

bool TraceDock::matches(int row) const {
    const QString filter = m_filter->text();
    return filter.isEmpty() || m_table->item(row, 2)->text().contains(filter, Qt::CaseInsensitive)
           || m_table->item(row, 3)->text().contains(filter, Qt::CaseInsensitive);
}

void TraceDock::add(long long step, double time, const QString &direction, const QString &text) {
    if (m_table->rowCount() >= kMaxRows)
        m_table->removeRow(0);
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    m_table->setItem(row, 0, new QTableWidgetItem(QString::number(step)));
    m_table->setItem(row, 1, new QTableWidgetItem(QString::number(time, 'g', 6)));
    m_table->setItem(row, 2, new QTableWidgetItem(direction));
    m_table->setItem(row, 3, new QTableWidgetItem(text));
    m_table->setRowHidden(row, !matches(row));
}

void TraceDock::applyFilter() {
    for (int row = 0; row < m_table->rowCount(); ++row)
        m_table->setRowHidden(row, !matches(row));
}

} // namespace yalta::monitor
