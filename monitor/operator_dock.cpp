#include "monitor/operator_dock.h"

#include "monitor/operator_choices.h"
#include "monitor/run_session.h"
#include "monitor/teleop_pad.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <set>

namespace yalta::monitor {

OperatorDock::OperatorDock(RunSession *session, QWidget *parent)
    : QDockWidget(tr("Operator"), parent)
    , m_session(session)
    , m_title(new QLabel(this))
    , m_waiting(new QWidget(this))
    , m_waitingLayout(new QVBoxLayout(m_waiting))
    , m_nothing(new QLabel(tr("nothing"), m_waiting))
    , m_events(new QComboBox(this))
    , m_pad(new TeleopPad(session, this)) {
    setObjectName(QStringLiteral("operatorDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    // Never squeezed below what it needs (the scroll area scrolls instead): rows that
    // come and go must not press the pad's buttons together.
    layout->setSizeConstraint(QLayout::SetMinimumSize);

    auto *commands = new QWidget(content);
    auto *interrupt = addButton(commands, QStringLiteral("interruptAllButton"), tr("Interrupt all"),
                                tr("Stop every running action and pause the clock"));
    auto *resume = addButton(commands, QStringLiteral("resumeAllButton"), tr("Resume"),
                             tr("Send back to every action the interruption stopped"));
    connect(interrupt, &QPushButton::clicked, &session->operatorCommands(),
            &OperatorCommands::interruptAll);
    connect(resume, &QPushButton::clicked, &session->operatorCommands(),
            &OperatorCommands::resumeAll);
    layout->addWidget(commands);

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
    connect(send, &QPushButton::clicked, this, [this] {
        m_session->operatorCommands().sendEvent(m_events->currentText().toStdString());
    });
    layout->addWidget(events);
    // The pad and the commands above the rows: rows that come and go never move them.
    layout->addWidget(m_pad);

    m_title->setObjectName(QStringLiteral("waitingTitle"));
    layout->addWidget(m_title);
    m_waiting->setObjectName(QStringLiteral("waitingPanel"));
    m_waiting->installEventFilter(this);
    m_waitingLayout->setContentsMargins(0, 0, 0, 0);
    m_waitingLayout->addWidget(m_nothing);
    layout->addWidget(m_waiting);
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

OperatorDock::Row &OperatorDock::addRow(const QString &key) {
    Row &row = m_rows[key];
    // What waits, on its own line (instance paths are long), then its buttons.
    row.widget = new QWidget(m_waiting);
    auto *rowLayout = new QVBoxLayout(row.widget);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    row.label = new QLabel(row.widget);
    row.label->setWordWrap(true);
    rowLayout->addWidget(row.label);
    auto *buttons = new QWidget(row.widget);
    auto *buttonsLayout = new QHBoxLayout(buttons);
    buttonsLayout->setContentsMargins(0, 0, 0, 0);
    rowLayout->addWidget(buttons);
    m_waitingLayout->addWidget(row.widget);
    return row;
}

void OperatorDock::refresh() {
    const std::vector<OperatorRow> rows = operatorRows(m_session);
    std::set<QString> waiting;
    bool forOperator = false;
    for (const OperatorRow &r : rows) {
        waiting.insert(r.key);
        forOperator = forOperator || r.waitsForOperator;
        auto found = m_rows.find(r.key);
        Row &row = found != m_rows.end() ? found->second : addRow(r.key);
        row.stale = false;
        row.state = r.state;
        row.label->setText(r.label);
        row.label->setEnabled(true);
        QWidget *buttons = row.widget->layout()->itemAt(1)->widget();
        for (const OperatorChoice &choice : r.choices) {
            QPushButton *&b = row.buttons[choice.name];
            if (!b) {
                b = addButton(buttons, choice.name, choice.text, choice.tip);
                // A click does not take the focus: a focused button that gets disabled
                // passes it on, and the scroll area would jump to show the next one.
                b->setFocusPolicy(Qt::TabFocus);
                // As narrow as its word: an action's five slots fit the dock's width.
                b->setMinimumWidth(b->fontMetrics().horizontalAdvance(choice.text) + 16);
                const QString key = r.key;
                const QString name = choice.name;
                connect(b, &QPushButton::pressed, this,
                        [this, key] { m_pressedState[key] = m_rows[key].state; });
                connect(b, &QPushButton::clicked, this, [this, key, name] { press(key, name); });
            }
            b->setText(choice.text);
            b->setToolTip(choice.tip);
            b->setEnabled(choice.enabled);
        }
    }
    for (auto &[key, row] : m_rows) {
        if (waiting.count(key) || row.stale)
            continue;
        row.stale = true;
        row.label->setText(row.label->text() + tr(" — no longer waits"));
        row.label->setEnabled(false);
        for (auto &[name, b] : row.buttons)
            b->setEnabled(false);
    }
    m_title->setText(forOperator ? tr("<b>Waiting for the operator</b>")
                                 : tr("<b>Nothing waits for the operator</b>"));
    sweep();
}

void OperatorDock::sweep(bool force) {
    if (!force && m_waiting->underMouse())
        return;
    for (auto it = m_rows.begin(); it != m_rows.end();) {
        if (!it->second.stale) {
            ++it;
            continue;
        }
        // Later: the row may be swept from inside its own button's clicked().
        it->second.widget->hide();
        it->second.widget->deleteLater();
        m_pressedState.erase(it->first);
        it = m_rows.erase(it);
    }
    m_nothing->setVisible(m_rows.empty());
}

void OperatorDock::press(const QString &key, const QString &name) {
    auto pressed = m_pressedState.find(key);
    auto row = m_rows.find(key);
    if (row == m_rows.end())
        return;
    const QString shown = pressed != m_pressedState.end() ? pressed->second : row->second.state;
    m_pressedState.erase(key);
    const Status sent = pressChoice(m_session, key, shown, name);
    if (!sent.ok())
        emit refused(QString::fromStdString(sent.error()));
}

bool OperatorDock::eventFilter(QObject *watched, QEvent *event) {
    if (watched == m_waiting && event->type() == QEvent::Leave)
        sweep(true);
    return QDockWidget::eventFilter(watched, event);
}

} // namespace yalta::monitor
