// The rules on the diagram (gui.md §3): a running action shows how many rules are active
// for it and lists them; the report's safety-distance rule of aller fires on an obstacle
// and is flagged on the node until the action ends; the §4.1 plan's inner motions get
// their badges in the composite windows.

#include "editor/diagram/diagram_scene.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/rule_badge.h"
#include "monitor/rule_badges.h"
#include "tests/monitor/run_fixture.h"

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

// aller with the report's safety rule (tests/core/controller_test.cpp), and an obstacle
// beside the arm's way.
const std::string kGuarded = R"((relation free 1)
(class aller (kind atomic) (params effecteur ou mode) (duration 0.5 4)
  (primitive move (effector effecteur) (target ou))
  (rule securite
    (when (and (< (attr effecteur "min_clearance") 0.05) (> (dist effecteur ou) 0.05)))
    (then (alarm "aller: distance de securite non respectee") (stop))))
(class pause (kind atomic) (params mode) (duration 0.2 1))
(action go aller (effecteur "bras1") (ou (vec 0.5 0 0)) (mode "auto"))
(action rest pause (mode "auto"))
(plan p (params) (seq (act ActAtom rest) (act ActAtom go)))
)";

const std::string kObstacle = R"({"classes": {"arm": {}, "thing": {}},
  "objects": {"bras1": {"class": "arm", "effector": true, "position": [0, 0, 0],
                        "speed": 0.5, "reach": 2.0},
              "obstacle": {"class": "thing", "position": [0.25, 0.02, 0]}},
  "facts": [["free", "bras1"]]})";

class RuleBadgesTest : public RunFixture {
protected:
    RuleBadge *badge(const std::string &id) const { return run()->ruleBadges()->badge(id); }
};

TEST_F(RuleBadgesTest, theSafetyRuleIsShownOnTheMotionAndFlaggedWhenItFires) {
    start(kGuarded, kObstacle);
    session()->clock().runUntil(0.1);
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    EXPECT_EQ(badge("0.0"), nullptr); // a class without rules
    ASSERT_TRUE(stepUntil([&] { return statusOf("0.1") == NodeStatus::Running; }));
    ASSERT_NE(badge("0.1"), nullptr);
    EXPECT_EQ(badge("0.1")->count(), 1);
    EXPECT_TRUE(badge("0.1")->fired().isEmpty());
    EXPECT_TRUE(badge("0.1")->toolTip().contains(QStringLiteral("securite: (when (and")))
        << badge("0.1")->toolTip().toStdString();

    // The arm comes within 5 cm of the obstacle: the rule fires and stops it.
    EXPECT_FALSE(session()->clock().runToEnd());
    ASSERT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    ASSERT_NE(badge("0.1"), nullptr); // kept on the trapped action: the operator sees why
    EXPECT_EQ(badge("0.1")->fired(), QStringList{QStringLiteral("securite")});
    EXPECT_TRUE(badge("0.1")->toolTip().contains(QStringLiteral("securite fired at")));

    // Terminated, the action is over: its badge goes.
    ASSERT_TRUE(click(QStringLiteral("terminate_go")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_NE(statusOf("0.1"), NodeStatus::Trapped);
    EXPECT_EQ(badge("0.1"), nullptr);
}

TEST_F(RuleBadgesTest, theConnectorAssemblysMotionsShowTheirRuleInTheCompositeWindows) {
    startFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    session()->clock().runUntil(0.3);
    const auto &windows = run()->compositeWindows()->windows();
    auto it = windows.find(QStringLiteral("0.0.0.0")); // chercher_male
    ASSERT_NE(it, windows.end());
    CompositeWindow *male = it->second;
    // Its first act, aller_objet, moves with the safety rule active.
    ASSERT_EQ(statusOf("0.0.0.0:0.0"), NodeStatus::Running);
    RuleBadge *b = male->ruleBadges()->badge("0.0");
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->count(), 1);
    EXPECT_TRUE(b->fired().isEmpty());
    // The composite act itself (chercher has no rules) gets none on the main diagram.
    EXPECT_EQ(run()->ruleBadges()->badge("0.0.0.0"), nullptr);
    ASSERT_TRUE(session()->clock().runToEnd());
    for (const auto &[id, window] : windows)
        for (const char *act : {"0.0", "0.1", "0.2"})
            EXPECT_EQ(window->ruleBadges()->badge(act), nullptr) << id.toStdString() << act;
}

} // namespace
} // namespace yalta::monitor::test
