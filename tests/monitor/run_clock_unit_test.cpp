// RunClock on its own (issue 15: the clock driver out of RunSession): step, play and
// pause, run to the end, and a timer turn at the fastest speed, on a controller with no
// window.

#include "monitor/run_clock.h"
#include "tests/monitor/controller_rig.h"
#include "tests/monitor/run_fixture.h"

#include <QEventLoop>
#include <QSignalSpy>
#include <QTimer>

namespace yalta::monitor::test {
namespace {

TEST(RunClockUnitTest, stepPerformsOneReactionAndLeavesTheClockPaused) {
    ControllerRig rig(kFetch, armWorld());
    RunClock clock(*rig.controller, nullptr);
    QSignalSpy state(&clock, &RunClock::stateChanged);
    clock.step();
    EXPECT_EQ(rig.observer.reactions, 1);
    EXPECT_FALSE(clock.playing());
    EXPECT_EQ(state.count(), 1);
}

TEST(RunClockUnitTest, playStartsTheTimerAndPauseStopsIt) {
    ControllerRig rig(kFetch, armWorld());
    RunClock clock(*rig.controller, nullptr);
    QSignalSpy state(&clock, &RunClock::stateChanged);
    clock.play();
    EXPECT_TRUE(clock.playing());
    clock.pause();
    EXPECT_FALSE(clock.playing());
    EXPECT_EQ(state.count(), 2);
    EXPECT_EQ(rig.observer.reactions, 0); // no timer turn came in between
}

TEST(RunClockUnitTest, aCompletedRunDoesNotPlayAgain) {
    ControllerRig rig(kFetch, armWorld());
    RunClock clock(*rig.controller, nullptr);
    ASSERT_TRUE(clock.runToEnd());
    EXPECT_TRUE(rig.controller->completed());
    EXPECT_EQ(clock.time(), rig.controller->time());
    QSignalSpy state(&clock, &RunClock::stateChanged);
    clock.play();
    EXPECT_FALSE(clock.playing());
    EXPECT_EQ(state.count(), 0);
}

TEST(RunClockUnitTest, aRunWaitingForTheOperatorHoldsItsClock) {
    ControllerRig rig(kClasses + "(plan p (params) (seq (react go_on)))\n", armWorld());
    RunClock clock(*rig.controller, nullptr);
    clock.runUntil(12.0);
    EXPECT_EQ(clock.time(), 0.0);
    EXPECT_FALSE(rig.controller->nextTime());
    EXPECT_FALSE(clock.runToEnd());
}

TEST(RunClockUnitTest, aNewSpeedKeepsTheTimeReached) {
    ControllerRig rig(kFetch, armWorld());
    RunClock clock(*rig.controller, nullptr);
    clock.step();
    const double reached = clock.time();
    clock.setSpeed(RunClock::kFastest);
    EXPECT_EQ(clock.speed(), RunClock::kFastest);
    EXPECT_EQ(clock.time(), reached);
}

// The timer's turns, at the fastest speed, take the plan to its end and stop the timer.
TEST(RunClockUnitTest, timerTurnsAtTheFastestSpeedRunThePlanToItsEnd) {
    ControllerRig rig(kFetch, armWorld());
    RunClock clock(*rig.controller, nullptr);
    clock.setSpeed(RunClock::kFastest);
    QEventLoop loop;
    QObject::connect(&clock, &RunClock::stateChanged, &loop, [&] {
        if (rig.controller->completed())
            loop.quit();
    });
    QTimer::singleShot(10'000, &loop, &QEventLoop::quit); // a guard, not a wait
    clock.play();
    loop.exec();
    EXPECT_TRUE(rig.controller->completed());
    EXPECT_FALSE(clock.playing());
}

} // namespace
} // namespace yalta::monitor::test
