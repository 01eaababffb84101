#include "monitor/replay_dock.h"

#include "monitor/replay_session.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

namespace yalta::monitor {

ReplayDock::ReplayDock(ReplaySession *session, QWidget *parent)
    : QDockWidget(tr("Replay"), parent)
    , m_session(session)
    , m_slider(new QSlider(Qt::Horizontal))
    , m_label(new QLabel)
    , m_speed(new QComboBox)
    , m_play(nullptr)
    , m_signals(new QListWidget) {
    setObjectName(QStringLiteral("replayDock"));
    auto *body = new QWidget;
    auto *column = new QVBoxLayout(body);
    auto *controls = new QHBoxLayout;
    QToolButton *first = button(QStringLiteral("replayFirst"), QStringLiteral("|◀"),
                                tr("Go back to before the first reaction (Home)"));
    first->setShortcut(QKeySequence(Qt::Key_Home));
    QToolButton *back = button(QStringLiteral("replayBack"), QStringLiteral("◀"),
                               tr("One reaction back (Shift+F10)"));
    back->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F10));
    m_play = button(QStringLiteral("replayPlay"), tr("Play"), tr("Play or pause the replay (F5)"));
    m_play->setShortcut(QKeySequence(Qt::Key_F5));
    QToolButton *forward = button(QStringLiteral("replayForward"), QStringLiteral("▶"),
                                  tr("One reaction forward (F10)"));
    forward->setShortcut(QKeySequence(Qt::Key_F10));
    QToolButton *last = button(QStringLiteral("replayLast"), QStringLiteral("▶|"),
                               tr("Go to after the last reaction (End)"));
    last->setShortcut(QKeySequence(Qt::Key_End));
    for (QToolButton *b : {first, back, m_play, forward, last})
        controls->addWidget(b);
    m_speed->setObjectName(QStringLiteral("replaySpeed"));
    m_speed->setToolTip(tr("Trace seconds per wall-clock second"));
    for (double speed : {0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 100.0})
        m_speed->addItem(QStringLiteral("%1×").arg(speed), speed);
    m_speed->setCurrentIndex(m_speed->findData(1.0));
    controls->addWidget(m_speed);
    controls->addStretch();
    column->addLayout(controls);

    m_slider->setObjectName(QStringLiteral("replaySlider"));
    m_slider->setToolTip(tr("The reaction shown on the diagram"));
    m_slider->setRange(0, session->count());
    m_slider->setPageStep(10);
    column->addWidget(m_slider);
    m_label->setObjectName(QStringLiteral("replayPositionLabel"));
    column->addWidget(m_label);
    m_signals->setObjectName(QStringLiteral("replaySignals"));
    m_signals->setToolTip(tr("The inputs and outputs of the reaction shown"));
    column->addWidget(m_signals, 1);
    setWidget(body);

    connect(first, &QToolButton::clicked, session, [session] { session->seek(0); });
    connect(back, &QToolButton::clicked, session, &ReplaySession::stepBack);
    connect(forward, &QToolButton::clicked, session, &ReplaySession::stepForward);
    connect(last, &QToolButton::clicked, session, [session] { session->seek(session->count()); });
    connect(m_play, &QToolButton::clicked, session,
            [session] { session->playing() ? session->pause() : session->play(); });
    connect(m_speed, &QComboBox::currentIndexChanged, this,
            [this] { m_session->setSpeed(m_speed->currentData().toDouble()); });
    connect(m_slider, &QSlider::valueChanged, session, &ReplaySession::seek);
    connect(session, &ReplaySession::positionChanged, this, &ReplayDock::showPosition);
    connect(session, &ReplaySession::stateChanged, this, &ReplayDock::showPosition);
    showPosition();
}

QToolButton *ReplayDock::button(const QString &name, const QString &text, const QString &tip) {
    auto *b = new QToolButton;
    b->setObjectName(name);
    b->setText(text);
    b->setToolTip(tip);
    return b;
}

void ReplayDock::showPosition() {
    const int position = m_session->position();
    m_slider->setValue(position); // no echo: seek() to the position it is at does nothing
    m_play->setText(m_session->playing() ? tr("Pause") : tr("Play"));
    const std::string &outcome = m_session->replay().outcome();
    m_label->setText(tr("step %1 of %2, t = %3 s%4")
                         .arg(position)
                         .arg(m_session->count())
                         .arg(m_session->time(), 0, 'f', 2)
                         .arg(position == m_session->count() && !outcome.empty()
                                  ? tr(" (%1)").arg(QString::fromStdString(outcome))
                                  : QString()));
    m_signals->clear();
    if (const control::ReplayReaction *reaction = m_session->current()) {
        for (const std::string &s : reaction->inputs)
            m_signals->addItem(tr("in   %1").arg(QString::fromStdString(s)));
        for (const std::string &s : reaction->outputs)
            m_signals->addItem(tr("out  %1").arg(QString::fromStdString(s)));
    }
}

} // namespace yalta::monitor
