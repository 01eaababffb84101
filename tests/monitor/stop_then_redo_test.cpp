// Issue 13, as an operator met it: in Run mode, Stop on a running action, then Redo,
// raised "action go is already running" and trapped it again. Redo restarts it from its
// preconditions and the arm goes on to its target (semantics.md §10); the time spent
// trapped raises no `late` alarm (control.md §5).

#include "monitor/alarm_dock.h"
#include "tests/monitor/run_fixture.h"

#include <QTableWidget>

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

class StopThenRedo : public RunFixture {};

TEST_F(StopThenRedo, redoAfterAStopRunsTheActionAgainWithoutANewAlarm) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    ASSERT_TRUE(click(QStringLiteral("stop_go")));
    ASSERT_TRUE(stepUntil([&] { return statusOf("0.0") == NodeStatus::Trapped; }));
    EXPECT_FALSE(session()->clock().runToEnd());
    QTableWidget *alarms = run()->alarmDock()->table();
    const int alarmsAfterStop = alarms->rowCount();
    ASSERT_TRUE(click(QStringLiteral("redo_go")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done);
    EXPECT_EQ(std::get<expr::Vec3>(*session()->kb().read("bras1.position")),
              (expr::Vec3{0.5, 0, 0}));
    // No alarm came after the stop's own: neither "already running" nor `late`.
    EXPECT_EQ(alarms->rowCount(), alarmsAfterStop);
}

} // namespace
} // namespace yalta::monitor::test
