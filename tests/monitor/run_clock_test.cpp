// issue 18, item 4: while the run waits for a scheduled input, the clock shown runs on,
// and the controller's clock with it: an operator's input given then is stamped with,
// and reacts at, the time the operator saw.

#include "tests/monitor/run_fixture.h"

#include <QSignalSpy>

namespace yalta::monitor::test {
namespace {

const std::string kBell = "(event go_on \"the operator lets the plan go on\")\n"
                          "(event bell \"the cell's bell\")\n"
                          "(plan p (params) (seq (react go_on) (react bell)))\n";

class RunClockTest : public RunFixture {
protected:
    void startWithScript(const std::string &plan, const std::string &script) {
        const QString planPath = m_files.write(QStringLiteral("plan.yalta"), plan);
        const QString scriptPath = m_files.write(QStringLiteral("bell.env"), script);
        m_window = std::make_unique<studio::MainWindow>();
        ASSERT_TRUE(m_window->openFile(planPath).ok());
        const Status started = m_window->startRun({}, scriptPath.toStdString());
        ASSERT_TRUE(started.ok()) << started.error();
        m_window->show();
    }
};

TEST_F(RunClockTest, anOperatorsEventDuringAScheduledWaitReactsAtTheTimeShown) {
    startWithScript(kBell, "at 20 send Revent(bell)\n");
    session()->clock().runUntil(12.0);
    // Waiting for the bell at 20: the clock shown and the controller's stand at 12.
    EXPECT_EQ(session()->clock().time(), 12.0);
    EXPECT_EQ(session()->controller().time(), 12.0);
    EXPECT_EQ(session()->controller().lastReactionTime(), 0.0);

    QSignalSpy reacted(session(), &RunSession::reacted);
    session()->operatorCommands().sendEvent("go_on");
    session()->clock().step();
    ASSERT_GE(reacted.count(), 1);
    EXPECT_EQ(reacted.first().at(1).toDouble(), 12.0) << "the time the operator saw";
    EXPECT_EQ(session()->controller().lastReactionTime(), 12.0);
    EXPECT_EQ(statusOf("0.0"), exec::NodeStatus::Done);

    // The bell still comes at 20, and the plan completes then.
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(session()->controller().lastReactionTime(), 20.0);
}

TEST_F(RunClockTest, withoutAScheduledInputTheClockWaitsWithTheOperator) {
    // Nothing scheduled: the run waits for the operator alone and its clock stays put.
    startWithScript(kBell, "");
    session()->clock().runUntil(12.0);
    EXPECT_EQ(session()->controller().time(), 0.0);
    EXPECT_EQ(session()->clock().time(), 0.0);
    EXPECT_TRUE(session()->stalled());
}

} // namespace
} // namespace yalta::monitor::test
