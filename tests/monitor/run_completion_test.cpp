// The report's §4.1 plan run in the monitor against the embedded world (gui.md §3): every
// node of the main plan and of each composite body ends done, the composite windows open
// and end in the plan's order. (The timer-driven clock: timing_test.cpp.)

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/text_view.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/status_overlay.h"
#include "tests/monitor/run_fixture.h"

#include <QToolBar>
#include <cmath>

namespace yalta::monitor::test {
namespace {

const QString kConnecteurs = QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta");
// The composite act nodes of the plan: chercher_male, chercher_femelle, assemblage.
const QString kMale = QStringLiteral("0.0.0.0");
const QString kFemale = QStringLiteral("0.0.1.0");
const QString kAssembly = QStringLiteral("0.1");

bool allDone(const editor::diagram::DiagramScene &scene) {
    for (const editor::diagram::NodeItem *item : scene.nodeItems())
        if (item->status() != exec::NodeStatus::Done)
            return false;
    return !scene.nodeItems().empty();
}

class ConnectorAssembly : public RunFixture {
protected:
    void SetUp() override {
        startFile(kConnecteurs);
        QObject::connect(
            run()->compositeWindows(), &CompositeWindows::windowOpened,
            [this](const QString &id) { m_log.push_back("open " + id.toStdString()); });
        QObject::connect(run()->compositeWindows(), &CompositeWindows::windowEnded,
                         [this](const QString &id) { m_log.push_back("end " + id.toStdString()); });
    }
    std::size_t at(const std::string &entry) const {
        return static_cast<std::size_t>(std::find(m_log.begin(), m_log.end(), entry)
                                        - m_log.begin());
    }
    std::vector<std::string> m_log;
};

TEST_F(ConnectorAssembly, runsToTheEndWithEveryNodeDoneAndTheCompositeWindowsInOrder) {
    ASSERT_TRUE(session()->clock().runToEnd());
    EXPECT_TRUE(allDone(*m_window->diagramPane()->scene()));
    const auto &windows = run()->compositeWindows()->windows();
    ASSERT_EQ(windows.size(), 3u);
    for (const auto &[id, window] : windows) {
        EXPECT_TRUE(window->ended()) << id.toStdString();
        EXPECT_TRUE(allDone(*window->scene())) << id.toStdString();
        EXPECT_EQ(window->scene()->nodeItems().size(), 4u) << id.toStdString(); // seq + 3 acts
    }
    // Both fetches open together (the par), end, and only then does the assembly open.
    ASSERT_EQ(m_log.size(), 6u);
    EXPECT_LT(at("open 0.0.0.0"), at("end 0.0.0.0"));
    EXPECT_LT(at("open 0.0.1.0"), at("end 0.0.0.0"));
    EXPECT_LT(at("end 0.0.0.0"), at("open 0.1"));
    EXPECT_LT(at("end 0.0.1.0"), at("open 0.1"));
    EXPECT_EQ(m_log.back(), "end 0.1");
    // The connectors were assembled, and the two arms are at the meeting place.
    EXPECT_TRUE(
        session()->kb().hasFact({"assembled", {std::string("male"), std::string("femelle")}}));
    for (const char *arm : {"bras1.position", "bras2.position"}) {
        const expr::Vec3 at = std::get<expr::Vec3>(*session()->kb().read(arm));
        const double d = std::hypot(at.x - 0.4, at.y, at.z - 0.3);
        EXPECT_LT(d, 0.06) << arm << " at " << expr::valueText(at);
    }
}

TEST_F(ConnectorAssembly, theStatusesOnTheDiagramFollowTheRunStepByStep) {
    // The par starts both fetches: their precondition first, then their bodies, in
    // their own windows; the assembly is still pending.
    editor::diagram::DiagramScene *scene = m_window->diagramPane()->scene();
    session()->clock().step();
    EXPECT_EQ(scene->nodeItem("0.0.0.0")->status(), exec::NodeStatus::Checking);
    EXPECT_EQ(run()->compositeWindows()->window(kMale), nullptr);
    ASSERT_TRUE(stepUntil([&] { return run()->compositeWindows()->window(kMale) != nullptr; }));
    EXPECT_EQ(scene->nodeItem("0.0.0.0")->status(), exec::NodeStatus::Running);
    EXPECT_EQ(scene->nodeItem("0.1")->status(), exec::NodeStatus::Pending);
    EXPECT_EQ(run()->compositeWindows()->window(kAssembly), nullptr);
    // Inside chercher_male the first move is asked for first (its precondition).
    CompositeWindow *male = run()->compositeWindows()->window(kMale);
    EXPECT_NE(male->scene()->nodeItem("0.0")->status(), exec::NodeStatus::Pending);
    EXPECT_EQ(male->scene()->nodeItem("0.2")->status(), exec::NodeStatus::Pending);
    EXPECT_FALSE(male->ended());
    // A running action is animated: its border pulses on the wall clock; done, it stops.
    editor::diagram::NodeItem *maleItem = scene->nodeItem("0.0.0.0");
    EXPECT_TRUE(QTest::qWaitFor([&] { return maleItem->pulse(); }, 2000));
    EXPECT_TRUE(QTest::qWaitFor([&] { return !maleItem->pulse(); }, 2000));
    ASSERT_TRUE(session()->clock().runToEnd());
    QTest::qWait(StatusOverlay::kPulseMs * 2);
    for (const editor::diagram::NodeItem *item : scene->nodeItems())
        EXPECT_FALSE(item->pulse()) << item->nodeId();
}

TEST(RunModeInTheMainWindow, aBadScriptOrWorldIsRefusedWithItsFileAndPlace) {
    editor::test::PlanFiles files;
    studio::MainWindow window;
    ASSERT_TRUE(window.openFile(kConnecteurs).ok());
    const QString script = files.write(QStringLiteral("bad.script"), "at 1 nonsense\n");
    const Status badScript = window.startRun({}, script.toStdString());
    ASSERT_FALSE(badScript.ok());
    // Placed as the CLI places it (cli.md §1): FILE:LINE:COL: error: ...
    EXPECT_EQ(badScript.error().rfind(script.toStdString() + ":1:", 0), 0u) << badScript.error();
    EXPECT_NE(badScript.error().find(": error: "), std::string::npos) << badScript.error();
    const QString world = files.write(QStringLiteral("bad.world.json"), "{\"effectors\": 3}\n");
    const Status badWorld = window.startRun(world.toStdString());
    ASSERT_FALSE(badWorld.ok());
    EXPECT_EQ(badWorld.error().rfind(world.toStdString() + ": error: /", 0), 0u)
        << badWorld.error();
    EXPECT_EQ(window.runMode(), nullptr);
}

TEST(RunModeInTheMainWindow, aPlanWithErrorsIsRefusedAndLeavingRunModeBringsTheEditorBack) {
    editor::test::PlanFiles files;
    studio::MainWindow window;
    ASSERT_TRUE(
        window.openFile(files.write(QStringLiteral("bad.yalta"), editor::test::kUnknownClassPlan))
            .ok());
    const Status refused = window.startRun();
    EXPECT_FALSE(refused.ok());
    EXPECT_EQ(window.runMode(), nullptr);

    ASSERT_TRUE(window.openFile(kConnecteurs).ok());
    window.show();
    ASSERT_TRUE(window.startRun().ok());
    EXPECT_FALSE(window.textView()->isVisible()); // the diagram gets the room
    ASSERT_NE(window.findChild<QToolBar *>(QStringLiteral("runToolBar")), nullptr);
    window.runMode()->session()->clock().runToEnd();
    EXPECT_EQ(window.diagramPane()->scene()->nodeItem("0.1")->status(), exec::NodeStatus::Done);
    window.stopRun();
    EXPECT_EQ(window.runMode(), nullptr);
    EXPECT_EQ(window.findChild<QToolBar *>(QStringLiteral("runToolBar")), nullptr);
    EXPECT_TRUE(window.textView()->isVisible());
    EXPECT_EQ(window.diagramPane()->scene()->nodeItem("0.1")->status(), std::nullopt);
}

} // namespace
} // namespace yalta::monitor::test
