// OperatorCommands on its own (issue 15: the operator's answers out of RunSession): each
// answer goes to the controller for the next reaction and says the run can move again;
// what the robot reported decides halted and manual.

#include "monitor/operator_commands.h"
#include "monitor/run_clock.h"
#include "tests/monitor/controller_rig.h"
#include "tests/monitor/run_fixture.h"

#include <QSignalSpy>

namespace yalta::monitor::test {
namespace {

TEST(OperatorCommandsTest, anEventIsDeliveredAtTheNextReaction) {
    ControllerRig rig(kClasses + "(plan p (params) (seq (react go_on)))\n", armWorld());
    RunClock clock(*rig.controller, nullptr);
    OperatorCommands commands(*rig.controller);
    EXPECT_FALSE(clock.runToEnd()); // waits for go_on
    QSignalSpy state(&commands, &OperatorCommands::stateChanged);
    commands.sendEvent("go_on");
    EXPECT_EQ(state.count(), 1);
    ASSERT_TRUE(rig.controller->nextTime()); // the run can move again
    EXPECT_TRUE(clock.runToEnd());
}

TEST(OperatorCommandsTest, aBranchChosenRunsThatBranch) {
    ControllerRig rig(kClasses
                          + R"((action a aller (effecteur "bras1") (ou (vec 0.5 0 0)) (mode "auto"))
(action b aller (effecteur "bras1") (ou (vec 0 0.5 0)) (mode "auto"))
(plan p (params) (seq (alt 1 (seq (act ActAtom a)) (seq (act ActAtom b)))))
)",
                      armWorld());
    RunClock clock(*rig.controller, nullptr);
    OperatorCommands commands(*rig.controller);
    EXPECT_FALSE(clock.runToEnd()); // the operator chooses
    commands.chooseBranch("1", 2);
    EXPECT_TRUE(clock.runToEnd());
    EXPECT_EQ(rig.controller->status("0.0.1.0"), exec::NodeStatus::Done) << "branch 2's act";
    EXPECT_NE(rig.controller->status("0.0.0.0"), exec::NodeStatus::Done) << "branch 1's act";
}

TEST(OperatorCommandsTest, interruptAllAndResumeAllReachTheController) {
    ControllerRig rig(kFetch, armWorld());
    RunClock clock(*rig.controller, nullptr);
    OperatorCommands commands(*rig.controller);
    clock.step(); // go starts moving
    QSignalSpy state(&commands, &OperatorCommands::stateChanged);
    commands.interruptAll();
    EXPECT_TRUE(rig.controller->interrupted());
    commands.resumeAll();
    EXPECT_FALSE(rig.controller->interrupted());
    EXPECT_EQ(state.count(), 2);
}

TEST(OperatorCommandsTest, theRobotsReportsSayWhatIsHaltedAndWhatIsManual) {
    ControllerRig rig(kFetch, armWorld());
    OperatorCommands commands(*rig.controller);
    commands.robotReported("go", "stop");
    EXPECT_TRUE(commands.halted("go"));
    commands.robotReported("go", "back");
    EXPECT_FALSE(commands.halted("go"));
    commands.robotReported("take", "manual");
    EXPECT_TRUE(commands.manual("take"));
    EXPECT_FALSE(commands.manual("go"));
    // The operator ends the manual action: it is no longer the operator's to drive.
    QSignalSpy state(&commands, &OperatorCommands::stateChanged);
    commands.actOn("take", "end");
    EXPECT_FALSE(commands.manual("take"));
    EXPECT_EQ(state.count(), 1);
}

} // namespace
} // namespace yalta::monitor::test
