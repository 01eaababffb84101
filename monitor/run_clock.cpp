#include "monitor/run_clock.h"

#include "control/controller.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace yalta::monitor {

RunClock::RunClock(control::Controller &controller, const control::Robot *robot, QObject *parent)
    : QObject(parent)
    , m_controller(controller)
    , m_robot(robot)
    , m_target(controller.time()) {
    m_timer.setInterval(kSlotIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &RunClock::turn);
}

double RunClock::time() const {
    return std::max(m_clock, m_controller.time());
}

void RunClock::play() {
    if (m_controller.completed() || m_controller.error())
        return;
    m_pauseRequested = false;
    m_target = std::max(m_target, m_controller.time());
    m_wall.start();
    m_timer.start();
    emit stateChanged();
}

void RunClock::pause() {
    m_timer.stop();
    m_pauseRequested = true;
    emit stateChanged();
}

void RunClock::step() {
    m_timer.stop();
    // The robot's ticks between two reactions are not reactions: go on to the next one.
    for (int i = 0; i < 100'000; ++i) {
        control::Controller::Advance done = m_controller.advance();
        if (done != control::Controller::Advance::Waited)
            break;
    }
    m_target = m_controller.time();
    emit stateChanged();
}

void RunClock::setSpeed(double speed) {
    m_speed = speed;
    m_target = time(); // no banked time from the old speed
    m_wall.start();
}

bool RunClock::runToEnd(long long maxAdvances) {
    for (long long i = 0; i < maxAdvances && advanceOnce(); ++i) {
    }
    emit stateChanged();
    return m_controller.completed();
}

void RunClock::runUntil(double time) {
    m_pauseRequested = false;
    advanceUntil(time, std::numeric_limits<int>::max(), 0);
    // Waiting for something scheduled after `time`: the clock stands at `time`, as the
    // display's would.
    m_controller.advanceClockTo(time);
    m_target = m_controller.time();
    emit stateChanged();
}

bool RunClock::advanceOnce() {
    if (!m_controller.nextTime())
        return false;
    m_controller.advance();
    return !m_controller.error();
}

bool RunClock::advanceUntil(double target, int limit, int budgetMs) {
    QElapsedTimer budget;
    budget.start();
    for (int i = 0; i < limit && (budgetMs <= 0 || budget.elapsed() < budgetMs); ++i) {
        if (m_robot && m_robot->pending() && !m_pauseRequested) {
            m_controller.advance(); // what the robot said, at the robot's time
            continue;
        }
        std::optional<double> next = m_controller.nextTime();
        if (!next || m_controller.error())
            return false;
        if (*next > target || m_pauseRequested)
            return true;
        m_controller.advance();
    }
    return true;
}

void RunClock::turn() {
    const double wall = m_wall.restart() / 1000.0;
    // On a robot the clock is the robot's: no speed, no jump ahead.
    m_target = m_robot               ? m_robot->clock().value_or(0.0)
               : m_speed == kFastest ? std::numeric_limits<double>::infinity()
                                     : m_target + wall * m_speed;
    const long long stepBefore = m_controller.step();
    const double timeBefore = m_controller.time();
    const double clockBefore = time();
    const bool canMove = advanceUntil(m_target, kMaxAdvancesPerSlot, kSlotBudgetMs);
    // Waiting for the operator, or as fast as possible: wall time spent now must not be
    // banked for later.
    if (!canMove || m_speed == kFastest)
        m_target = m_controller.time();
    // Waiting for something scheduled: the clock runs on towards it at the chosen speed.
    const std::optional<double> next = m_controller.nextTime();
    m_clock = canMove && next ? std::min(m_target, *next) : m_controller.time();
    const double reachedByAdvances = m_controller.time();
    // The controller's clock goes along with the one shown, so that an operator's input
    // given now reacts at the time the operator sees (issue 18); at *fastest* the wait was
    // jumped over already.
    if (canMove && m_speed != kFastest)
        m_controller.advanceClockTo(m_clock);
    if (m_controller.completed() || m_controller.error())
        m_timer.stop();
    // Once per turn, not per reaction: what waits is known only after the controller has
    // answered the reaction's outputs (a motion started, a confirmation asked).
    // The wait's clock alone moving is a clockMoved(), not a change of state.
    if (!playing() || m_controller.step() != stepBefore || reachedByAdvances != timeBefore)
        emit stateChanged();
    else if (time() != clockBefore)
        emit clockMoved(time());
}

} // namespace yalta::monitor
