#pragma once

#include <QToolBar>

class QAction;
class QActionGroup;
class QComboBox;
class QLabel;
class QMenu;

namespace yalta::monitor {

class RunSession;

// The clock controls of Run mode (control.md §4): play, pause, step one reaction, the
// speed (0.1x-100x of wall time, or as fast as possible), Interrupt all / Resume, and the
// run's state and simulated time (RunClock::time()). The clock actions and the speed
// menu also go into the main window's Run menu.
class RunToolBar : public QToolBar {
    Q_OBJECT

public:
    explicit RunToolBar(RunSession *session, QWidget *parent = nullptr);

    QAction *playAction() const { return m_play; }
    QAction *pauseAction() const { return m_pause; }
    QAction *stepAction() const { return m_step; }
    QComboBox *speedCombo() const { return m_speed; }
    // Run ▸ Speed: each speed of the combo (checked as it is), Faster (Ctrl+Shift+Up) and
    // Slower (Ctrl+Shift+Down); the main window puts it and the clock actions in its menu.
    QMenu *speedMenu() const { return m_speedMenu; }
    QAction *fasterAction() const { return m_faster; }
    QAction *slowerAction() const { return m_slower; }
    QLabel *stateLabel() const { return m_state; }

private:
    void showState();
    void buildSpeedMenu();

    RunSession *m_session;
    QAction *m_play;
    QAction *m_pause;
    QAction *m_step;
    QComboBox *m_speed;
    QLabel *m_state;
    QMenu *m_speedMenu;
    QActionGroup *m_speedGroup;
    QAction *m_faster = nullptr;
    QAction *m_slower = nullptr;
};

} // namespace yalta::monitor
