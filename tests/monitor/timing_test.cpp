// The report's §4.1 plan on Run mode's timer (control.md §4): at 100x and as fast as
// possible the event loop never stalls for more than 50 ms (issue 6's figure), and at 1x
// the simulated clock follows the wall clock and stops when paused. These tests measure
// wall time, so they run alone (RUN_SERIAL), not beside other tests.

#include "editor/diagram/diagram_scene.h"
#include "plan_generator.h"
#include "tests/monitor/run_fixture.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <algorithm>
#include <cstdio>

namespace yalta::monitor::test {
namespace {

const QString kConnecteurs = QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta");

class ConnectorAssemblyOnTimer : public RunFixture {
protected:
    void SetUp() override {
        startFile(kConnecteurs);
        // The window's first paint is not the run's: it is done before the probe starts.
        ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
        QCoreApplication::processEvents();
    }
};

// Runs on the QTimer at a speed until the plan completes, and measures the longest gap
// between two turns of the event loop meanwhile (the window must never freeze).
double runOnTimer(RunSession *session, double speed, int timeoutMs) {
    QEventLoop loop;
    QObject::connect(session, &RunSession::stateChanged, &loop, [&] {
        if (session->completed())
            loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    QElapsedTimer sinceLast;
    double longest = 0.0;
    QTimer probe;
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        longest = std::max(longest, static_cast<double>(sinceLast.restart()));
    });
    session->setSpeed(speed);
    session->play();
    sinceLast.start();
    probe.start();
    loop.exec();
    EXPECT_TRUE(session->completed());
    return longest;
}

TEST_F(ConnectorAssemblyOnTimer, atOneHundredTimesTheEventLoopNeverStallsFor50Ms) {
    QElapsedTimer wall;
    wall.start();
    const double longest = runOnTimer(session(), 100.0, 20000);
    const double seconds = wall.elapsed() / 1000.0;
    std::printf("[ figures  ] 100x: %.1f s simulated in %.2f s wall, longest loop gap %.0f ms\n",
                session()->controller().time(), seconds, longest);
    EXPECT_LT(longest, 50.0);
    EXPECT_EQ(statusOf("0"), exec::NodeStatus::Done);
    // 16 s of plan at 100x take at least 0.16 s of wall time: the clock is scaled.
    EXPECT_GE(seconds, session()->controller().time() / 100.0 * 0.9);
}

TEST_F(ConnectorAssemblyOnTimer, asFastAsPossibleStillTurnsTheEventLoop) {
    const double longest = runOnTimer(session(), RunSession::kFastest, 20000);
    std::printf("[ figures  ] fastest: longest loop gap %.0f ms\n", longest);
    EXPECT_LT(longest, 50.0);
}

TEST_F(ConnectorAssemblyOnTimer, atOneTimesTheSimulatedClockFollowsTheWallClock) {
    session()->setSpeed(1.0);
    QElapsedTimer wall;
    wall.start();
    session()->play();
    QTest::qWait(300);
    session()->pause();
    const double simulated = session()->controller().time();
    EXPECT_GT(session()->controller().step(), 0);
    // Never ahead of wall time (one tick of slack), whatever the machine's load.
    EXPECT_LE(simulated, wall.elapsed() / 1000.0 + 0.05);
    const double paused = simulated;
    QTest::qWait(50);
    EXPECT_EQ(session()->controller().time(), paused);
}

// Issue 6's figure: on a 5,000-action plan, one reaction's status changes reach the
// diagram (the items recoloured and the dirty part of the view repainted) in 2 ms. The
// reactions that change the root seq's status (the first and the last) repaint the root's
// box, which is the whole plan: those are held to one frame (16 ms) instead.
TEST(RunModeOnALargePlan, oneReactionsStatusChangesReachTheDiagramInTwoMilliseconds) {
    editor::test::PlanFiles files;
    studio::MainWindow window;
    ASSERT_TRUE(
        window.openFile(files.write(QStringLiteral("big.yalta"), bench::generatePlan(5000))).ok());
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(window.startRun().ok());
    QCoreApplication::processEvents();
    RunSession *session = window.runMode()->session();
    editor::diagram::DiagramScene *scene = window.diagramPane()->scene();
    ASSERT_GE(scene->nodeItems().size(), 5000u);
    std::vector<std::pair<std::string, exec::NodeStatus>> changes;
    QObject::connect(session, &RunSession::nodeStatusChanged,
                     [&](const QString &id, exec::NodeStatus status) {
                         changes.emplace_back(id.toStdString(), status);
                     });
    double worst = 0.0;
    double rootWorst = 0.0;
    std::size_t most = 0;
    for (int i = 0; i < 30; ++i) {
        changes.clear();
        session->step();
        QCoreApplication::processEvents(); // the run's own repaint
        // The same changes again, measured alone: undone, then applied and repainted.
        for (const auto &[id, status] : changes)
            scene->setStatus(id, std::nullopt);
        QCoreApplication::processEvents();
        QElapsedTimer applying;
        applying.start();
        for (const auto &[id, status] : changes)
            scene->setStatus(id, status);
        QCoreApplication::processEvents();
        const double ms = applying.nsecsElapsed() / 1e6;
        const bool root = std::any_of(changes.begin(), changes.end(),
                                      [](const auto &change) { return change.first == "0"; });
        (root ? rootWorst : worst) = std::max(root ? rootWorst : worst, ms);
        if (!root)
            most = std::max(most, changes.size());
    }
    std::printf("[ figures  ] 5,000 actions: one reaction's statuses (up to %zu changes) on the "
                "diagram in at most %.2f ms; the root's start (whole plan) %.2f ms\n",
                most, worst, rootWorst);
    EXPECT_GT(most, 0u);
    EXPECT_LT(worst, 2.0);
    EXPECT_GT(rootWorst, 0.0);
    EXPECT_LT(rootWorst, 16.0);
}

} // namespace
} // namespace yalta::monitor::test
