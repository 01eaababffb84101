#include "monitor/operator_dock.h"

#include "monitor/operator_choices.h"
#include "monitor/run_session.h"
#include "monitor/teleop_pad.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

namespace yalta::monitor {

OperatorDock::OperatorDock(RunSession *session, QWidget *parent)
    : QDockWidget(tr("Operator"), parent)
    , m_session(session)
    , m_waiting(new QWidget(this))
    , m_waitingLayout(new QVBoxLayout(m_waiting))
    , m_events(new QComboBox(this))
    , m_pad(new TeleopPad(session, this)) {
    setObjectName(QStringLiteral("operatorDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);

    auto *commands = new QWidget(content);
    auto *interrupt = addButton(commands, QStringLiteral("interruptAllButton"), tr("Interrupt all"),
                                tr("Stop every running action and pause the clock"));
    auto *resume = addButton(commands, QStringLiteral("resumeAllButton"), tr("Resume"),
                             tr("Send back to every action the interruption stopped"));
    connect(interrupt, &QPushButton::clicked, session, &RunSession::interruptAll);
    connect(resume, &QPushButton::clicked, session, &RunSession::resumeAll);
    layout->addWidget(commands);

    layout->addWidget(new QLabel(tr("<b>Waiting for the operator</b>"), content));
    m_waiting->setObjectName(QStringLiteral("waitingPanel"));
    m_waitingLayout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_waiting);

    auto *events = new QWidget(content);
    auto *eventsLayout = new QHBoxLayout(events);
    eventsLayout->setContentsMargins(0, 0, 0, 0);
    m_events->setObjectName(QStringLiteral("eventCombo"));
    m_events->setToolTip(tr("Every event the plan declares"));
    for (const lang::EventDecl &event : session->program().events)
        m_events->addItem(QString::fromStdString(event.name.text));
    eventsLayout->addWidget(m_events, 1);
    auto *send = addButton(events, QStringLiteral("sendEventButton"), tr("Send"),
                           tr("Send the chosen event to the plan"));
    send->setEnabled(m_events->count() > 0);
    connect(send, &QPushButton::clicked, this,
            [this] { m_session->sendEvent(m_events->currentText().toStdString()); });
    layout->addWidget(events);
    layout->addWidget(m_pad);
    layout->addStretch(1);

    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setWidget(content);
    setWidget(scroll);

    connect(session, &RunSession::reacted, this, &OperatorDock::refresh);
    connect(session, &RunSession::stateChanged, this, &OperatorDock::refresh);
    connect(session, &RunSession::robotReported, this, &OperatorDock::refresh);
    refresh();
}

QPushButton *OperatorDock::addButton(QWidget *row,
                                     const QString &name,
                                     const QString &text,
                                     const QString &tip) {
    if (!row->layout()) {
        auto *rowLayout = new QHBoxLayout(row);
        rowLayout->setContentsMargins(0, 0, 0, 0);
    }
    auto *button = new QPushButton(text, row);
    button->setObjectName(name);
    button->setToolTip(tip);
    row->layout()->addWidget(button);
    return button;
}

QString OperatorDock::waitingKey() const {
    QString key;
    const control::Controller &controller = m_session->controller();
    for (const exec::Waiting &w : controller.waiting()) {
        key += QString::fromStdString(w.node + ' ' + w.what + ' ' + w.name + ' ' + w.state);
        if (w.what == "action")
            key += QStringLiteral(" %1%2")
                       .arg(m_session->halted(w.name))
                       .arg(m_session->manual(w.name));
        key += QLatin1Char('|');
    }
    for (const std::string &action : controller.awaitingConfirmation())
        key += QStringLiteral("confirm ") + QString::fromStdString(action) + QLatin1Char('|');
    return key;
}

void OperatorDock::refresh() {
    const QString key = waitingKey();
    if (key == m_shownKey)
        return;
    m_shownKey = key;
    rebuild();
}

void OperatorDock::rebuild() {
    // Later: a button may be rebuilt away from inside its own clicked().
    while (QLayoutItem *item = m_waitingLayout->takeAt(0)) {
        item->widget()->hide();
        item->widget()->deleteLater();
        delete item;
    }
    const control::Controller &controller = m_session->controller();
    // What waits, on its own line (instance paths are long), then its buttons.
    auto addRow = [this](const QString &label) {
        auto *title = new QLabel(label, m_waiting);
        title->setWordWrap(true);
        m_waitingLayout->addWidget(title);
        auto *row = new QWidget(m_waiting);
        auto *rowLayout = new QHBoxLayout(row);
        rowLayout->setContentsMargins(0, 0, 0, 0);
        m_waitingLayout->addWidget(row);
        return row;
    };
    RunSession *session = m_session;
    auto addChoices = [&](const QString &label, const std::vector<OperatorChoice> &choices) {
        if (choices.empty())
            return;
        QWidget *row = addRow(label);
        for (const OperatorChoice &choice : choices) {
            QPushButton *b = addButton(row, choice.name, choice.text, choice.tip);
            b->setEnabled(choice.enabled);
            connect(b, &QPushButton::clicked, session, choice.press);
        }
    };
    for (const exec::Waiting &w : controller.waiting()) {
        const QString name = QString::fromStdString(w.name);
        const QString label = w.what == "alt" ? tr("Alternative %1").arg(name)
                              : w.what == "event"
                                  ? tr("Event %1").arg(name)
                                  : tr("%1 (%2)").arg(name, QString::fromStdString(w.state));
        addChoices(label, choicesFor(session, w, session->shownId(w.node)));
    }
    for (const std::string &action : controller.awaitingConfirmation())
        addChoices(tr("%1 waits for confirmation").arg(QString::fromStdString(action)),
                   {confirmChoice(session, action)});
    if (m_waitingLayout->count() == 0)
        m_waitingLayout->addWidget(new QLabel(tr("nothing"), m_waiting));
}

} // namespace yalta::monitor
