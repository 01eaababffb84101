#include "monitor/run_tool_bar.h"

#include "monitor/run_session.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>

namespace yalta::monitor {

RunToolBar::RunToolBar(RunSession *session, QWidget *parent)
    : QToolBar(tr("Run"), parent)
    , m_session(session)
    , m_speed(new QComboBox(this))
    , m_state(new QLabel(this)) {
    setObjectName(QStringLiteral("runToolBar"));
    m_play = addAction(tr("Play"), session, &RunSession::play);
    m_play->setObjectName(QStringLiteral("runPlayAction"));
    m_play->setShortcut(QKeySequence(Qt::Key_F5));
    m_play->setToolTip(tr("Run the plan on the simulated clock (F5)"));
    m_pause = addAction(tr("Pause"), session, &RunSession::pause);
    m_pause->setObjectName(QStringLiteral("runPauseAction"));
    m_pause->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    m_pause->setToolTip(tr("Pause the clock (Shift+F5)"));
    m_step = addAction(tr("Step"), session, &RunSession::step);
    m_step->setObjectName(QStringLiteral("runStepAction"));
    m_step->setShortcut(QKeySequence(Qt::Key_F10));
    m_step->setToolTip(tr("Perform one reaction of the plan (F10)"));

    m_speed->setObjectName(QStringLiteral("speedCombo"));
    m_speed->setToolTip(tr("Simulated seconds per wall-clock second"));
    for (double speed : {0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0})
        m_speed->addItem(QStringLiteral("%1×").arg(speed), speed);
    m_speed->addItem(tr("fastest"), RunSession::kFastest);
    m_speed->setCurrentIndex(m_speed->findData(1.0));
    addWidget(m_speed);
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this] { m_session->setSpeed(m_speed->currentData().toDouble()); });

    addSeparator();
    QAction *interrupt = addAction(tr("Interrupt all"), session, &RunSession::interruptAll);
    interrupt->setObjectName(QStringLiteral("interruptAllAction"));
    interrupt->setToolTip(tr("Stop every running action and pause the clock"));
    QAction *resume = addAction(tr("Resume"), session, &RunSession::resumeAll);
    resume->setObjectName(QStringLiteral("resumeAllAction"));
    resume->setToolTip(tr("Send back to every action the interruption stopped"));
    addSeparator();
    m_state->setObjectName(QStringLiteral("runStateLabel"));
    addWidget(m_state);

    connect(session, &RunSession::stateChanged, this, &RunToolBar::showState);
    connect(session, &RunSession::reacted, this, &RunToolBar::showState);
    showState();
}

void RunToolBar::showState() {
    m_play->setEnabled(!m_session->playing() && !m_session->completed());
    m_pause->setEnabled(m_session->playing());
    m_step->setEnabled(!m_session->completed());
    m_state->setText(tr("  t = %1 s, step %2: %3")
                         .arg(m_session->controller().time(), 0, 'f', 2)
                         .arg(m_session->controller().step())
                         .arg(m_session->stateText()));
}

} // namespace yalta::monitor
