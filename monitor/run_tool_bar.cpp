#include "monitor/run_tool_bar.h"

#include "monitor/run_session.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QLabel>
#include <QMenu>
#include <algorithm>

namespace yalta::monitor {

RunToolBar::RunToolBar(RunSession *session, QWidget *parent)
    : QToolBar(tr("Run"), parent)
    , m_session(session)
    , m_speed(new QComboBox(this))
    , m_state(new QLabel(this))
    , m_speedMenu(new QMenu(tr("Spee&d"), this))
    , m_speedGroup(new QActionGroup(this)) {
    setObjectName(QStringLiteral("runToolBar"));
    m_play = addAction(tr("Play"), &session->clock(), &RunClock::play);
    m_play->setObjectName(QStringLiteral("runPlayAction"));
    m_play->setShortcut(QKeySequence(Qt::Key_F5));
    m_play->setToolTip(tr("Run the plan on the simulated clock (F5)"));
    m_pause = addAction(tr("Pause"), &session->clock(), &RunClock::pause);
    m_pause->setObjectName(QStringLiteral("runPauseAction"));
    m_pause->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    m_pause->setToolTip(tr("Pause the clock (Shift+F5)"));
    m_step = addAction(tr("Step"), &session->clock(), &RunClock::step);
    m_step->setObjectName(QStringLiteral("runStepAction"));
    m_step->setShortcut(QKeySequence(Qt::Key_F10));
    m_step->setToolTip(tr("Perform one reaction of the plan (F10)"));

    m_speed->setObjectName(QStringLiteral("speedCombo"));
    m_speed->setToolTip(tr("Simulated seconds per wall-clock second"));
    for (double speed : {0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0})
        m_speed->addItem(QStringLiteral("%1×").arg(speed), speed);
    m_speed->addItem(tr("fastest"), RunClock::kFastest);
    m_speed->setCurrentIndex(m_speed->findData(1.0));
    addWidget(m_speed);
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this] { m_session->clock().setSpeed(m_speed->currentData().toDouble()); });
    buildSpeedMenu();

    addSeparator();
    QAction *interrupt = addAction(tr("Interrupt all"), &session->operatorCommands(),
                                   &OperatorCommands::interruptAll);
    interrupt->setObjectName(QStringLiteral("interruptAllAction"));
    interrupt->setToolTip(tr("Stop every running action and pause the clock"));
    QAction *resume =
        addAction(tr("Resume"), &session->operatorCommands(), &OperatorCommands::resumeAll);
    resume->setObjectName(QStringLiteral("resumeAllAction"));
    resume->setToolTip(tr("Send back to every action the interruption stopped"));
    addSeparator();
    m_state->setObjectName(QStringLiteral("runStateLabel"));
    addWidget(m_state);

    connect(session, &RunSession::stateChanged, this, &RunToolBar::showState);
    connect(session, &RunSession::reacted, this, &RunToolBar::showState);
    connect(&session->clock(), &RunClock::clockMoved, this, &RunToolBar::showState);
    showState();
}

void RunToolBar::buildSpeedMenu() {
    m_speedMenu->setObjectName(QStringLiteral("speedMenu"));
    m_faster = m_speedMenu->addAction(tr("&Faster"), this, [this] {
        m_speed->setCurrentIndex(std::min(m_speed->currentIndex() + 1, m_speed->count() - 1));
    });
    m_faster->setObjectName(QStringLiteral("fasterAction"));
    m_faster->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Up));
    m_faster->setStatusTip(tr("The next speed up (Ctrl+Shift+Up)"));
    m_slower = m_speedMenu->addAction(tr("&Slower"), this, [this] {
        m_speed->setCurrentIndex(std::max(m_speed->currentIndex() - 1, 0));
    });
    m_slower->setObjectName(QStringLiteral("slowerAction"));
    m_slower->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Down));
    m_slower->setStatusTip(tr("The next speed down (Ctrl+Shift+Down)"));
    m_speedMenu->addSeparator();
    for (int i = 0; i < m_speed->count(); ++i) {
        QAction *speed = m_speedMenu->addAction(m_speed->itemText(i));
        speed->setCheckable(true);
        speed->setChecked(i == m_speed->currentIndex());
        m_speedGroup->addAction(speed);
        connect(speed, &QAction::triggered, this, [this, i] { m_speed->setCurrentIndex(i); });
    }
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this](int index) { m_speedGroup->actions().at(index)->setChecked(true); });
}

void RunToolBar::showState() {
    m_play->setEnabled(!m_session->clock().playing() && !m_session->completed());
    m_pause->setEnabled(m_session->clock().playing());
    m_step->setEnabled(!m_session->completed());
    m_state->setText(tr("  t = %1 s, step %2: %3")
                         .arg(m_session->clock().time(), 0, 'f', 2)
                         .arg(m_session->controller().step())
                         .arg(m_session->stateText()));
}

} // namespace yalta::monitor
