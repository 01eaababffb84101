// Teleoperation on its own (issue 15: teleoperation out of RunSession): a jog, a grasp and
// a release go through the simulated world and are logged as operator edits; what the
// world refuses comes back and logs nothing; on a robot, all are refused.

#include "monitor/teleoperation.h"
#include "tests/monitor/controller_rig.h"
#include "tests/monitor/run_fixture.h"

#include <QSignalSpy>

namespace yalta::monitor::test {
namespace {

std::optional<expr::Value> positionOf(ControllerRig &rig, const std::string &object) {
    return rig.file.kb.read(object + ".position");
}

TEST(TeleoperationTest, aJogMovesTheEffectorAndIsLoggedAsAnOperatorEdit) {
    ControllerRig rig(kFetch, armWorld());
    Teleoperation pad(*rig.controller, rig.file.kb, *rig.simulated, false);
    QSignalSpy state(&pad, &Teleoperation::stateChanged);
    ASSERT_TRUE(pad.jog("bras1", 0.1, 0, 0).ok());
    EXPECT_EQ(positionOf(rig, "bras1"), expr::Value(expr::Vec3{0.1, 0, 0}));
    ASSERT_EQ(rig.observer.edits.size(), 1u);
    EXPECT_EQ(rig.observer.edits.front().rfind("jog bras1 by ", 0), 0u)
        << rig.observer.edits.front();
    EXPECT_EQ(state.count(), 1);
}

TEST(TeleoperationTest, aGraspWithinReachTakesTheObjectAndAReleaseLetsItGo) {
    ControllerRig rig(kFetch, armWorld("[0.5, 0, 0]"));
    Teleoperation pad(*rig.controller, rig.file.kb, *rig.simulated, false);
    const Status far = pad.grasp("bras1", "male"); // 50 cm away
    EXPECT_FALSE(far.ok());
    EXPECT_TRUE(rig.observer.edits.empty());
    ASSERT_TRUE(pad.jog("bras1", 0.5, 0, 0).ok());
    const Status taken = pad.grasp("bras1", "male");
    ASSERT_TRUE(taken.ok()) << taken.error();
    ASSERT_TRUE(pad.release("bras1").ok());
    EXPECT_EQ(rig.observer.edits,
              (std::vector<std::string>{rig.observer.edits.front(), "grasp male with bras1",
                                        "release with bras1"}));
}

TEST(TeleoperationTest, onARobotEveryCommandIsRefused) {
    ControllerRig rig(kFetch, armWorld());
    Teleoperation pad(*rig.controller, rig.file.kb, *rig.simulated, true);
    QSignalSpy state(&pad, &Teleoperation::stateChanged);
    EXPECT_FALSE(pad.jog("bras1", 0.1, 0, 0).ok());
    EXPECT_FALSE(pad.grasp("bras1", "male").ok());
    EXPECT_FALSE(pad.release("bras1").ok());
    EXPECT_EQ(positionOf(rig, "bras1"), expr::Value(expr::Vec3{0, 0, 0}));
    EXPECT_TRUE(rig.observer.edits.empty());
    EXPECT_EQ(state.count(), 0);
}

} // namespace
} // namespace yalta::monitor::test
