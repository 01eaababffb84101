// The report's §4.1 plan on Run mode's timer (control.md §4): at 100x and as fast as
// possible the event loop never stalls for more than 50 ms (issue 6's figure), and at 1x
// the simulated clock follows the wall clock and stops when paused. These tests measure
// wall time, so they run alone (RUN_SERIAL), not beside other tests.

#include "tests/monitor/run_fixture.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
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

} // namespace
} // namespace yalta::monitor::test
