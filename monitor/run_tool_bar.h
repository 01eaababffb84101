#pragma once

#include <QToolBar>

class QAction;
class QComboBox;
class QLabel;

namespace yalta::monitor {

class RunSession;

// The clock controls of Run mode (control.md §4): play, pause, step one reaction, the
// speed (0.1x-100x of wall time, or as fast as possible), Interrupt all / Resume, and the
// run's state and simulated time.
class RunToolBar : public QToolBar {
    Q_OBJECT

public:
    explicit RunToolBar(RunSession *session, QWidget *parent = nullptr);

    QAction *playAction() const { return m_play; }
    QAction *pauseAction() const { return m_pause; }
    QAction *stepAction() const { return m_step; }
    QComboBox *speedCombo() const { return m_speed; }
    QLabel *stateLabel() const { return m_state; }

private:
    void showState();

    RunSession *m_session;
    QAction *m_play;
    QAction *m_pause;
    QAction *m_step;
    QComboBox *m_speed;
    QLabel *m_state;
};

} // namespace yalta::monitor
