#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace yalta::control {
class Controller;
class Robot;
} // namespace yalta::control

namespace yalta::monitor {

// The clock of a run in the studio (control.md §4, gui.md §3): it drives the controller
// from a QTimer on the GUI thread, paused until play(); step() performs one reaction. The
// simulated clock follows wall time scaled by speed() (0.1x-100x, or as fast as possible),
// or a real robot's own clock; each timer turn does bounded work (at most
// kMaxAdvancesPerSlot advances and about kSlotBudgetMs of wall time) so that the window
// never freezes. RunSession owns it; the controller (and the robot) must outlive it. It
// emits stateChanged() when it starts, stops or moved the run, clockMoved() when only the
// clock shown moved.
class RunClock : public QObject {
    Q_OBJECT

public:
    static constexpr int kSlotIntervalMs = 10;
    static constexpr int kSlotBudgetMs = 10;
    static constexpr int kMaxAdvancesPerSlot = 2000;
    static constexpr double kFastest = 0.0; // speed(): as fast as possible

    // robot: the real robot whose clock the run follows, or none (a simulated world).
    RunClock(control::Controller &controller,
             const control::Robot *robot,
             QObject *parent = nullptr);

    void play();
    void pause();
    void step();
    bool playing() const { return m_timer.isActive(); }
    void setSpeed(double speed); // simulated seconds per wall second; kFastest
    double speed() const { return m_speed; }
    // Runs headless until the plan completes or nothing can happen without the operator,
    // or maxAdvances; for --screenshot and tests. Returns whether the plan completed.
    bool runToEnd(long long maxAdvances = 1'000'000);
    // Runs headless up to the simulated time (every reaction and tick due by then; a run
    // that then waits for something scheduled later has its clock at `time`); for tests
    // and for stopping a run at a chosen moment.
    void runUntil(double time);
    // The simulated clock as shown (issue 18): while the run waits for a scheduled input
    // it runs on at speed() from the last reaction's time towards the input's, as far as
    // the wall clock has taken it (at *fastest* it jumps); otherwise the controller's time.
    double time() const;

signals:
    // Playing, paused, completed, stalled: the clock's state or the run's changed; also
    // once per timer turn in which the run moved.
    void stateChanged();
    // time() moved on while the run waits for something scheduled (nothing else changed).
    void clockMoved(double time);

private:
    void turn();
    // One advance of the controller; false when nothing can happen.
    bool advanceOnce();
    // Advances while the next thing due is at `target` or before, at most `limit` times
    // and, with a budget, for about that many milliseconds; false when nothing can happen.
    bool advanceUntil(double target, int limit, int budgetMs);

    control::Controller &m_controller;
    const control::Robot *m_robot;
    QTimer m_timer;
    QElapsedTimer m_wall; // since the last turn
    double m_speed = 1.0;
    double m_target = 0.0; // the simulated time the wall clock has reached
    double m_clock = 0.0;  // time(): m_target, held short of the next thing due
    // pause() from inside a reaction (a breakpoint): the turn's loop stops after it.
    bool m_pauseRequested = false;
};

} // namespace yalta::monitor
