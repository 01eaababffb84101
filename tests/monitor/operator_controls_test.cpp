// The operator's controls of Run mode (gui.md §3, control.md §4), clicked in the panel:
// an event and an alternative's branch; a failed grasp trapped, then redone after the KB
// is fixed; Stop then Back; Interrupt all / Resume; a `semi` start confirmed; a `manual`
// action driven with the teleoperation pad and ended. Alarms select their node.

#include "control/embedded_run.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/alarm_dock.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/run_tool_bar.h"
#include "monitor/teleop_pad.h"
#include "monitor/trace_dock.h"
#include "tests/monitor/run_fixture.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

expr::Vec3 positionOf(RunSession *session, const std::string &object) {
    return std::get<expr::Vec3>(*session->kb().read(object + ".position"));
}

class OperatorControls : public RunFixture {};

TEST_F(OperatorControls, anAwaitedEventAndAnAlternativesBranchAreSentFromThePanel) {
    start(kClasses + R"((action a aller (effecteur "bras1") (ou (vec 0.2 0 0)) (mode "auto"))
(action b aller (effecteur "bras1") (ou (vec 0 0.2 0)) (mode "auto"))
(plan p (params) (seq (react go_on) (alt 1 (seq (act ActAtom a)) (seq (act ActAtom b)))))
)",
          armWorld());
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_TRUE(session()->stalled());
    // Every declared event is in the list; the awaited one has its own button.
    EXPECT_EQ(run()->operatorDock()->eventCombo()->findText(QStringLiteral("go_on")), 0);
    EXPECT_EQ(button(QStringLiteral("branch_1_1")), nullptr);
    ASSERT_TRUE(click(QStringLiteral("event_go_on")));
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done);
    EXPECT_EQ(button(QStringLiteral("event_go_on")), nullptr);
    ASSERT_NE(button(QStringLiteral("branch_1_1")), nullptr);
    ASSERT_TRUE(click(QStringLiteral("branch_1_2")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1.1.0"), NodeStatus::Done);
    EXPECT_EQ(statusOf("0.1.0.0"), NodeStatus::Skipped);
    EXPECT_EQ(positionOf(session(), "bras1"), (expr::Vec3{0, 0.2, 0}));
    // The operator's inputs are in the trace.
    QTableWidget *trace = run()->traceDock()->table();
    bool sawBranch = false;
    for (int row = 0; row < trace->rowCount(); ++row)
        sawBranch = sawBranch
                    || (trace->item(row, 2)->text() == QStringLiteral("operator")
                        && trace->item(row, 3)->text().startsWith(QStringLiteral("Ralt(1")));
    EXPECT_TRUE(sawBranch);
    // The filter keeps only the rows that mention its text.
    run()->traceDock()->filterEdit()->setText(QStringLiteral("ralt"));
    int shown = 0;
    for (int row = 0; row < trace->rowCount(); ++row) {
        if (trace->isRowHidden(row))
            continue;
        ++shown;
        EXPECT_TRUE(trace->item(row, 3)->text().contains(QStringLiteral("Ralt")));
    }
    EXPECT_GE(shown, 1);
    EXPECT_LT(shown, trace->rowCount());
}

TEST_F(OperatorControls, aFailedGraspIsLoggedTrappedAndRedoneAfterTheKbIsFixed) {
    start(kFetch, armWorld("[0.7, 0, 0]")); // out of the gripper's reach at (0.5, 0, 0)
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    // A failure is not an interruption: Back stays disabled; Redo and Terminate are offered.
    ASSERT_NE(button(QStringLiteral("back_take")), nullptr);
    EXPECT_FALSE(button(QStringLiteral("back_take"))->isEnabled());
    ASSERT_NE(button(QStringLiteral("terminate_take")), nullptr);
    EXPECT_EQ(m_window->diagramPane()->scene()->nodeItem("0.1")->status(), NodeStatus::Trapped);

    // The operator puts the connector within reach, then redoes the grasp.
    ASSERT_TRUE(session()->kb().setValue("male.position", expr::Vec3{0.5, 0, 0}).ok());
    ASSERT_TRUE(click(QStringLiteral("redo_take")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_TRUE(session()->kb().hasFact({"holds", {std::string("bras1"), std::string("male")}}));
    EXPECT_EQ(m_window->diagramPane()->scene()->nodeItem("0.1")->status(), NodeStatus::Done);
}

TEST_F(OperatorControls, aPreconditionAlarmIsLoggedAndClickingItSelectsTheNode) {
    // bras1 is not free: take's precondition fails.
    start(kFetch, armWorld("[0.5, 0, 0]", "[]"));
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    QTableWidget *alarms = run()->alarmDock()->table();
    ASSERT_GE(alarms->rowCount(), 1);
    EXPECT_EQ(alarms->item(0, 1)->text(), QStringLiteral("take"));
    EXPECT_EQ(alarms->item(0, 2)->text(), QStringLiteral("pre"));
    EXPECT_FALSE(alarms->item(0, 3)->text().isEmpty());
    editor::diagram::DiagramScene *scene = m_window->diagramPane()->scene();
    scene->clearSelection();
    QTest::mouseClick(alarms->viewport(), Qt::LeftButton, {},
                      alarms->visualItemRect(alarms->item(0, 3)).center());
    EXPECT_EQ(scene->selectedIds(), std::vector<std::string>{"0.1"});
    // Terminate gives the action up: the plan ends.
    ASSERT_TRUE(click(QStringLiteral("terminate_take")));
    EXPECT_TRUE(session()->clock().runToEnd());
}

TEST_F(OperatorControls, aStoppedMotionIsResumedWithBack) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    // Moving on the robot is not waiting for the operator.
    EXPECT_TRUE(run()->toolBar()->stateLabel()->text().endsWith(QStringLiteral("paused")))
        << run()->toolBar()->stateLabel()->text().toStdString();
    ASSERT_TRUE(click(QStringLiteral("stop_go")));
    ASSERT_TRUE(stepUntil([&] { return statusOf("0.0") == NodeStatus::Trapped; }));
    EXPECT_FALSE(session()->clock().runToEnd());
    const expr::Vec3 stoppedAt = positionOf(session(), "bras1");
    EXPECT_LT(stoppedAt.x, 0.5);
    ASSERT_TRUE(click(QStringLiteral("back_go")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(positionOf(session(), "bras1"), (expr::Vec3{0.5, 0, 0}));
}

TEST_F(OperatorControls, interruptAllPausesTheClockAndResumeFinishesTheRun) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4);
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    ASSERT_TRUE(click(QStringLiteral("interruptAllButton")));
    ASSERT_TRUE(stepUntil([&] { return statusOf("0.0") == NodeStatus::Trapped; }));
    const double pausedAt = session()->controller().time();
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(session()->controller().time(), pausedAt);
    EXPECT_TRUE(button(QStringLiteral("back_go"))->isEnabled());
    ASSERT_TRUE(click(QStringLiteral("resumeAllButton")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(positionOf(session(), "bras1"), (expr::Vec3{0.5, 0, 0}));
}

TEST_F(OperatorControls, aSemiStartWaitsForTheConfirmButton) {
    start(kClasses + R"((action s aller (effecteur "bras1") (ou (vec 0.1 0 0)) (mode "semi"))
(plan p (params) (seq (act ActAtom s)))
)",
          armWorld());
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(positionOf(session(), "bras1"), (expr::Vec3{0, 0, 0}));
    ASSERT_TRUE(click(QStringLiteral("confirm_s")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(positionOf(session(), "bras1"), (expr::Vec3{0.1, 0, 0}));
}

TEST_F(OperatorControls, aManualActionIsDrivenWithThePadAndEnded) {
    start(kClasses + R"((action m aller (effecteur "bras1") (ou (vec 0.5 0 0)) (mode "manual"))
(plan p (params) (seq (act ActAtom m)))
)",
          armWorld());
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Running);
    ASSERT_NE(button(QStringLiteral("end_m")), nullptr);
    // Stop keeps its place, disabled: a manual action is ended or terminated (issue 18).
    ASSERT_NE(button(QStringLiteral("stop_m")), nullptr);
    EXPECT_FALSE(button(QStringLiteral("stop_m"))->isEnabled());
    TeleopPad *pad = run()->operatorDock()->teleopPad();
    pad->effectorCombo()->setCurrentText(QStringLiteral("bras1"));
    pad->stepSpin()->setValue(0.1);
    for (const char *name : {"jog_+x", "jog_+x", "jog_+z"})
        QTest::mouseClick(pad->findChild<QPushButton *>(QLatin1String(name)), Qt::LeftButton);
    const expr::Vec3 jogged = positionOf(session(), "bras1");
    EXPECT_NEAR(jogged.x, 0.2, 1e-9);
    EXPECT_NEAR(jogged.z, 0.1, 1e-9);
    ASSERT_TRUE(click(QStringLiteral("end_m")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done);
    // The robot never ran the primitive: the arm is where the pad left it.
    EXPECT_EQ(positionOf(session(), "bras1"), jogged);
}

TEST_F(OperatorControls, clickingAnAlarmInsideACompositeOpensItsWindowAndSelectsTheNode) {
    // The §4.1 plan in the embedded world, bras1 not free: chercher_male's grasp fails its
    // precondition inside the composite.
    std::string world = control::defaultWorldText();
    const std::string busy = R"(["free", "bras1"],)";
    ASSERT_NE(world.find(busy), std::string::npos);
    world.erase(world.find(busy), busy.size());
    startFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"),
              m_files.write(QStringLiteral("busy.world.json"), world).toStdString());
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0.0.0:0.1"), NodeStatus::Trapped);
    QTableWidget *alarms = run()->alarmDock()->table();
    ASSERT_EQ(alarms->rowCount(), 1);
    EXPECT_EQ(alarms->item(0, 1)->text(), QStringLiteral("chercher_male.prendre_objet"));
    // The operator closed the composite's window; the alarm brings it back.
    CompositeWindow *male = run()->compositeWindows()->window(QStringLiteral("0.0.0.0"));
    ASSERT_NE(male, nullptr);
    EXPECT_EQ(male->scene()->nodeItem("0.1")->status(), NodeStatus::Trapped);
    male->close();
    EXPECT_FALSE(male->isVisible());
    QTest::mouseClick(alarms->viewport(), Qt::LeftButton, {},
                      alarms->visualItemRect(alarms->item(0, 0)).center());
    EXPECT_TRUE(male->isVisible());
    EXPECT_EQ(male->scene()->selectedIds(), std::vector<std::string>{"0.1"});
}

} // namespace
} // namespace yalta::monitor::test
