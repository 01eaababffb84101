// The teleoperation pad's grasp and release (control.md §4, manual mode): a `manual`
// grasp driven from the pad end to end — jog to the connector, grasp it, carry it,
// release it, end the action — and the world and the KB reflect each move.

#include "monitor/teleop_pad.h"
#include "monitor/trace_dock.h"
#include "tests/monitor/run_fixture.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTableWidget>

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

expr::Vec3 positionOf(RunSession *session, const std::string &object) {
    return std::get<expr::Vec3>(*session->kb().read(object + ".position"));
}

class TeleopGrasp : public RunFixture {
protected:
    void press(const char *name) {
        TeleopPad *pad = run()->operatorDock()->teleopPad();
        QPushButton *b = pad->findChild<QPushButton *>(QLatin1String(name));
        ASSERT_NE(b, nullptr) << name;
        QTest::mouseClick(b, Qt::LeftButton);
    }
};

TEST_F(TeleopGrasp, aManualGraspIsDrivenWithThePadFromReachToRelease) {
    start(kClasses + R"((action m prendre (effecteur "bras1") (quoi "male") (mode "manual"))
(plan p (params) (seq (act ActAtom m)))
)",
          armWorld("[0.2, 0, 0]"));
    EXPECT_FALSE(session()->clock().runToEnd());
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    TeleopPad *pad = run()->operatorDock()->teleopPad();
    pad->effectorCombo()->setCurrentText(QStringLiteral("bras1"));
    ASSERT_GE(pad->objectCombo()->findText(QStringLiteral("male")), 0);
    EXPECT_LT(pad->objectCombo()->findText(QStringLiteral("bras1")), 0); // no effectors
    pad->objectCombo()->setCurrentText(QStringLiteral("male"));
    pad->stepSpin()->setValue(0.1);

    // Too far: the world refuses, and says why.
    press("graspButton");
    EXPECT_TRUE(pad->feedback()->text().contains(QStringLiteral("not within 2 cm")))
        << pad->feedback()->text().toStdString();
    EXPECT_EQ(session()->world().holding("bras1"), "");

    press("jog_+x");
    press("jog_+x");
    press("graspButton");
    EXPECT_EQ(session()->world().holding("bras1"), "male");
    // Carried: the connector moves with the arm.
    press("jog_+z");
    EXPECT_NEAR(positionOf(session(), "male").z, 0.1, 1e-9);
    EXPECT_NEAR(positionOf(session(), "male").x, 0.2, 1e-9);
    press("releaseButton");
    EXPECT_EQ(session()->world().holding("bras1"), "");
    press("releaseButton"); // nothing left to release
    EXPECT_TRUE(pad->feedback()->text().contains(QStringLiteral("holds nothing")));
    press("jog_-x");
    EXPECT_NEAR(positionOf(session(), "male").x, 0.2, 1e-9); // left where it was put
    EXPECT_NEAR(positionOf(session(), "bras1").x, 0.1, 1e-9);

    ASSERT_TRUE(click(QStringLiteral("end_m")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done);
    // The action's effects: the operator took the connector.
    EXPECT_TRUE(session()->kb().hasFact({"holds", {std::string("bras1"), std::string("male")}}));
    // Each move is in the trace as the operator's.
    QStringList rows;
    QTableWidget *trace = run()->traceDock()->table();
    for (int row = 0; row < trace->rowCount(); ++row)
        if (trace->item(row, 2)->text() == QStringLiteral("operator"))
            rows << trace->item(row, 3)->text();
    EXPECT_TRUE(rows.contains(QStringLiteral("grasp male with bras1")));
    EXPECT_TRUE(rows.contains(QStringLiteral("release with bras1")));
    EXPECT_GE(rows.filter(QStringLiteral("jog bras1")).size(), 4);
}

} // namespace
} // namespace yalta::monitor::test
