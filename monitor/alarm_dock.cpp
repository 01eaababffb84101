#include "monitor/alarm_dock.h"

#include "monitor/run_session.h"

#include <QHeaderView>
#include <QTableWidget>

namespace yalta::monitor {

AlarmDock::AlarmDock(RunSession *session, QWidget *parent)
    : QDockWidget(tr("Alarms"), parent)
    , m_table(new QTableWidget(0, 4, this)) {
    setObjectName(QStringLiteral("alarmDock"));
    m_table->setObjectName(QStringLiteral("alarmTable"));
    m_table->setHorizontalHeaderLabels({tr("Time"), tr("Action"), tr("Cause"), tr("Reason")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setToolTip(tr("Click an alarm to show its node"));
    // Instance paths are long and differ at their ends: the middle goes (issue 18).
    m_table->setTextElideMode(Qt::ElideMiddle);
    m_table->setWordWrap(false);
    m_table->horizontalHeader()->resizeSection(1, 220);
    setWidget(m_table);
    connect(session, &RunSession::alarmRaised, this, &AlarmDock::add);
    connect(m_table, &QTableWidget::cellClicked, this, [this](int row, int) {
        const QString node = m_table->item(row, 0)->data(Qt::UserRole).toString();
        if (!node.isEmpty())
            emit nodeActivated(node);
    });
}

void AlarmDock::add(double time,
                    const QString &action,
                    const QString &cause,
                    const QString &reason,
                    const QString &nodeId) {
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    auto *when = new QTableWidgetItem(QString::number(time, 'g', 6));
    when->setData(Qt::UserRole, nodeId);
    m_table->setItem(row, 0, when);
    auto *who = new QTableWidgetItem(action);
    who->setToolTip(action);
    m_table->setItem(row, 1, who);
    m_table->setItem(row, 2, new QTableWidgetItem(cause));
    auto *why = new QTableWidgetItem(reason);
    why->setToolTip(reason);
    m_table->setItem(row, 3, why);
    m_table->scrollToBottom();
}

} // namespace yalta::monitor
