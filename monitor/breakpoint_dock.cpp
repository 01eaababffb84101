#include "monitor/breakpoint_dock.h"

#include "monitor/breakpoints.h"
#include "monitor/run_node.h"

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace yalta::monitor {

BreakpointDock::BreakpointDock(Breakpoints *breakpoints,
                               const lang::Program &program,
                               QWidget *parent)
    : QDockWidget(tr("Breakpoints"), parent)
    , m_breakpoints(breakpoints)
    , m_program(program)
    , m_list(new QListWidget)
    , m_remove(new QPushButton(tr("Remove")))
    , m_hit(new QLabel) {
    setObjectName(QStringLiteral("breakpointDock"));
    auto *body = new QWidget;
    auto *column = new QVBoxLayout(body);
    m_list->setObjectName(QStringLiteral("breakpointList"));
    m_list->setToolTip(tr("Nodes where the run pauses when they start or trap (F9 toggles one "
                          "on the selected node); double-click to show one"));
    column->addWidget(m_list, 1);
    m_remove->setObjectName(QStringLiteral("removeBreakpoint"));
    m_remove->setToolTip(tr("Remove the selected breakpoint"));
    column->addWidget(m_remove);
    m_hit->setObjectName(QStringLiteral("breakpointHit"));
    m_hit->setWordWrap(true);
    column->addWidget(m_hit);
    setWidget(body);

    connect(breakpoints, &Breakpoints::changed, this, &BreakpointDock::refill);
    connect(breakpoints, &Breakpoints::hit, this,
            [this](const QString &runId, exec::NodeStatus status) {
                m_hit->setText(
                    tr("Paused: %1 %2")
                        .arg(describe(runId), QString::fromLatin1(exec::statusName(status))));
            });
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (QListWidgetItem *item = m_list->currentItem())
            m_breakpoints->remove(item->data(Qt::UserRole).toString());
    });
    connect(m_list, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem *item) {
        emit nodeActivated(item->data(Qt::UserRole).toString());
    });
    refill();
}

QString BreakpointDock::describe(const QString &runId) const {
    const RunNode node = findRunNode(m_program, runId.toStdString());
    if (!node.node)
        return runId;
    // An action or a react by its name, another construct by its keyword.
    const bool named =
        node.node->kind == lang::NodeKind::Act || node.node->kind == lang::NodeKind::React;
    const QString what = named ? QString::fromStdString(node.node->name.text)
                               : QString::fromLatin1(lang::nodeKeyword(node.node->kind));
    return tr("%1 (%2)").arg(what, runId);
}

void BreakpointDock::refill() {
    m_list->clear();
    for (const QString &runId : m_breakpoints->ids()) {
        auto *item = new QListWidgetItem(describe(runId), m_list);
        item->setData(Qt::UserRole, runId);
    }
    m_remove->setEnabled(m_list->count() > 0);
    if (m_list->count() > 0)
        m_list->setCurrentRow(0);
}

} // namespace yalta::monitor
