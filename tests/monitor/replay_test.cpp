// The replay of a recorded trace (gui.md §3): the trace `yalta run` writes of the report's
// §4.1 plan in the embedded world, replayed on the diagram, shows at every step, going
// forward and back, the statuses the live run showed after that reaction; composite
// windows open as they do live. A trace of another plan, or a malformed line, is refused
// with its line number.

#include "control/embedded_run.h"
#include "control/trace_writer.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/plan_document.h"
#include "kb/world_file.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/replay_dock.h"
#include "monitor/replay_mode.h"
#include "monitor/replay_session.h"
#include "tests/monitor/run_fixture.h"

#include <QAction>
#include <QFile>
#include <QLabel>
#include <QSlider>
#include <QToolButton>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace yalta::monitor::test {
namespace {

const QString kConnecteurs = QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta");

using Statuses = std::map<std::string, exec::NodeStatus>;
using SceneStatuses = std::map<std::string, std::optional<exec::NodeStatus>>;

std::string fileText(const QString &path) {
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    return file.readAll().toStdString();
}

SceneStatuses sceneStatuses(const editor::diagram::DiagramScene &scene) {
    SceneStatuses statuses;
    for (const editor::diagram::NodeItem *item : scene.nodeItems())
        statuses[item->nodeId()] = item->status();
    return statuses;
}

class ReplayFixture : public RunFixture {
protected:
    // Opens the §4.1 plan in the editor only: a replay is not a run.
    void openOnly() {
        m_window = std::make_unique<studio::MainWindow>();
        ASSERT_TRUE(m_window->openFile(kConnecteurs).ok());
        m_window->show();
    }
};

class Replay : public ReplayFixture {
protected:
    // The trace of the document's plan as `yalta run` writes it, in the embedded world.
    std::string recordTrace() {
        std::ostringstream out;
        control::TraceWriter writer(out);
        Result<kb::WorldFile> world = kb::readWorldFile(control::defaultWorldText());
        EXPECT_TRUE(world.ok());
        const control::RunResult result =
            control::runEmbedded(std::make_shared<lang::Program>(m_window->document()->program()),
                                 std::move(world).value(), nullptr, control::RunLimits{}, writer);
        EXPECT_EQ(result.outcome, control::Outcome::Completed);
        return out.str();
    }
    ReplaySession *replay() const { return m_window->replayMode()->session(); }
    // The replay's status of every node the live run reported.
    Statuses replayed() const {
        Statuses statuses;
        for (const auto &[id, status] : m_everyNode)
            statuses[id] = replay()->nodeStatus(id);
        return statuses;
    }

    Statuses m_everyNode; // every run-time id the live run reported, as Pending
};

TEST_F(Replay, reachesTheLiveRunsStatusesAtEveryStepForwardAndBack) {
    startFile(kConnecteurs);
    const QString tracePath = m_files.write(QStringLiteral("run.jsonl"), recordTrace());

    // The live run, one reaction at a time: every node's status after each.
    QObject::connect(session(), &StatusFeed::nodeStatusChanged,
                     [this](const QString &id, exec::NodeStatus) {
                         m_everyNode.emplace(id.toStdString(), exec::NodeStatus::Pending);
                     });
    std::vector<Statuses> live;
    std::vector<SceneStatuses> liveScene;
    auto snapshot = [&] {
        Statuses statuses;
        for (const auto &[id, status] : m_everyNode)
            statuses[id] = statusOf(id);
        live.push_back(statuses);
        liveScene.push_back(sceneStatuses(*m_window->diagramPane()->scene()));
    };
    snapshot();
    while (!session()->completed() && session()->controller().nextTime()) {
        session()->clock().step();
        snapshot();
    }
    ASSERT_TRUE(session()->completed());
    // Ids first seen late were pending before: fill the early snapshots in.
    for (Statuses &statuses : live)
        for (const auto &[id, pending] : m_everyNode)
            statuses.emplace(id, pending);
    m_window->stopRun();

    const Status started = m_window->startReplay(tracePath);
    ASSERT_TRUE(started.ok()) << started.error();
    ASSERT_EQ(replay()->count() + 1, static_cast<int>(live.size()));
    EXPECT_EQ(replay()->replay().outcome(), "completed");
    const editor::diagram::DiagramScene &scene = *m_window->diagramPane()->scene();
    EXPECT_EQ(sceneStatuses(scene), liveScene[0]);
    for (int k = 1; k <= replay()->count(); ++k) {
        replay()->seek(k);
        ASSERT_EQ(replayed(), live[k]) << "forward, step " << k;
        ASSERT_EQ(sceneStatuses(scene), liveScene[k]) << "forward, step " << k;
    }
    // The composite windows opened as live: both fetches and the assembly, all ended.
    const auto &windows = m_window->replayMode()->compositeWindows()->windows();
    ASSERT_EQ(windows.size(), 3u);
    for (const auto &[id, window] : windows) {
        EXPECT_TRUE(window->ended()) << id.toStdString();
        // Open (docked tabs: only the front one is on screen, issue 18).
        EXPECT_TRUE(window->toggleViewAction()->isChecked()) << id.toStdString();
    }
    for (int k = replay()->count() - 1; k >= 0; --k) {
        replay()->seek(k);
        ASSERT_EQ(replayed(), live[k]) << "back, step " << k;
        ASSERT_EQ(sceneStatuses(scene), liveScene[k]) << "back, step " << k;
    }
    // Back at the start, no composite has started: their windows are gone again.
    for (const auto &[id, window] : windows)
        EXPECT_FALSE(window->toggleViewAction()->isChecked()) << id.toStdString();
}

TEST_F(Replay, theTimelineDockStepsAndSeeksTheReplay) {
    openOnly();
    const QString tracePath = m_files.write(QStringLiteral("run.jsonl"), recordTrace());
    ASSERT_TRUE(m_window->startReplay(tracePath).ok());
    ReplayDock *dock = m_window->replayMode()->dock();
    auto *forward = dock->findChild<QToolButton *>(QStringLiteral("replayForward"));
    auto *back = dock->findChild<QToolButton *>(QStringLiteral("replayBack"));
    auto *last = dock->findChild<QToolButton *>(QStringLiteral("replayLast"));
    ASSERT_TRUE(forward && back && last);
    QTest::mouseClick(forward, Qt::LeftButton);
    QTest::mouseClick(forward, Qt::LeftButton);
    EXPECT_EQ(replay()->position(), 2);
    EXPECT_EQ(dock->slider()->value(), 2);
    QTest::mouseClick(back, Qt::LeftButton);
    EXPECT_EQ(replay()->position(), 1);
    EXPECT_TRUE(dock->positionLabel()->text().startsWith(QStringLiteral("step 1 of ")));
    dock->slider()->setValue(5);
    EXPECT_EQ(replay()->position(), 5);
    QTest::mouseClick(last, Qt::LeftButton);
    EXPECT_EQ(replay()->position(), replay()->count());
    EXPECT_TRUE(dock->positionLabel()->text().endsWith(QStringLiteral("(completed)")));
    // Every node of the main plan ends done, as in the live run.
    for (const editor::diagram::NodeItem *item : m_window->diagramPane()->scene()->nodeItems())
        EXPECT_EQ(item->status(), exec::NodeStatus::Done) << item->nodeId();
}

TEST_F(Replay, playingMovesOnAtTheTracesPaceUpToTheEnd) {
    openOnly();
    const QString tracePath = m_files.write(QStringLiteral("run.jsonl"), recordTrace());
    ASSERT_TRUE(m_window->startReplay(tracePath).ok());
    replay()->setSpeed(100.0);
    replay()->play();
    EXPECT_TRUE(replay()->playing());
    // Driven by its timer: wait for the end (at most one reaction per turn), no timing
    // asserted.
    for (int i = 0; i < 100000 && replay()->playing(); ++i)
        QTest::qWait(ReplaySession::kPlayIntervalMs);
    EXPECT_FALSE(replay()->playing());
    EXPECT_EQ(replay()->position(), replay()->count());
}

class ReplayRefused : public ReplayFixture {
protected:
    std::string refusal(const std::string &trace) {
        openOnly();
        const Status started =
            m_window->startReplay(m_files.write(QStringLiteral("bad.jsonl"), trace));
        EXPECT_FALSE(started.ok());
        EXPECT_EQ(m_window->replayMode(), nullptr);
        return started.ok() ? std::string() : started.error();
    }
};

TEST_F(ReplayRefused, aMalformedLineWithItsNumber) {
    const std::string error =
        refusal("{\"kind\":\"reaction\",\"step\":1,\"time\":0,\"in\":[],\"out\":[[\"Qval\","
                "\"male.position\"],[\"Qval\",\"femelle.position\"]],\"internal\":[],"
                "\"ignored\":[]}\n"
                "{\"kind\":\"reaction\",\"step\":2,\"time\":0,\"in\":[[\"Rval\"\n");
    EXPECT_NE(error.find("bad.jsonl:line 2: not a JSON object"), std::string::npos) << error;
}

TEST_F(ReplayRefused, aTraceOfAnotherPlanWithTheLineThatDiffers) {
    const std::string error = refusal(
        "{\"kind\":\"reaction\",\"step\":1,\"time\":0,\"in\":[],\"out\":[[\"Qact\",\"act1\","
        "\"pre\"]],\"internal\":[],\"ignored\":[]}\n");
    EXPECT_NE(error.find("line 1: not a trace of this plan"), std::string::npos) << error;
    EXPECT_NE(error.find("[\"Qact\",\"act1\",\"pre\"]"), std::string::npos) << error;
}

TEST_F(ReplayRefused, aReactionOutOfOrder) {
    const std::string error =
        refusal("{\"kind\":\"robot\",\"time\":0,\"action\":\"a\",\"what\":\"start\"}\n"
                "{\"kind\":\"reaction\",\"step\":3,\"time\":0,\"in\":[],\"out\":[]}\n");
    EXPECT_NE(error.find("line 2: reaction 3 where reaction 1 was due"), std::string::npos)
        << error;
}

} // namespace
} // namespace yalta::monitor::test

namespace yalta::monitor::test {
namespace {

// Run ▸ Save Trace (issue 15, item 3): the session keeps a trace of the run it drives,
// through its own subscription beside the monitor's; saved, it is the trace `yalta run`
// writes of the same run, and replay opens it.
TEST_F(Replay, aTraceSavedFromTheStudioIsTheCliTraceAndReplaysTheRun) {
    startFile(kConnecteurs);
    const std::string cliTrace = recordTrace();
    ASSERT_TRUE(session()->clock().runToEnd());
    const QString savedPath = m_files.path(QStringLiteral("saved"));
    m_window->setTracePathPrompt([&] { return savedPath; });
    QAction *save = m_window->findChild<QAction *>(QStringLiteral("saveTraceAction"));
    ASSERT_NE(save, nullptr);
    ASSERT_TRUE(save->isEnabled());
    save->trigger();
    const std::string saved = fileText(savedPath + QStringLiteral(".jsonl"));
    EXPECT_EQ(saved, cliTrace);
    m_window->stopRun();
    EXPECT_FALSE(save->isEnabled());

    const Status started = m_window->startReplay(savedPath + QStringLiteral(".jsonl"));
    ASSERT_TRUE(started.ok()) << started.error();
    EXPECT_EQ(replay()->replay().outcome(), "completed");
    EXPECT_GT(replay()->count(), 5);
}

TEST_F(Replay, aTraceSavedMidRunHasNoEndLineAndReplaysTheReactionsSoFar) {
    startFile(kConnecteurs);
    for (int i = 0; i < 5; ++i)
        session()->clock().step();
    ASSERT_FALSE(session()->completed());
    const long long steps = session()->controller().step();
    ASSERT_GT(steps, 0);
    const QString savedPath = m_files.path(QStringLiteral("partial.jsonl"));
    ASSERT_TRUE(session()->saveTrace(savedPath.toStdString()).ok());
    const std::string saved = fileText(savedPath);
    EXPECT_EQ(saved.find("\"kind\":\"end\""), std::string::npos) << saved;
    m_window->stopRun();

    ASSERT_TRUE(m_window->startReplay(savedPath).ok());
    EXPECT_EQ(replay()->count(), steps);
    EXPECT_EQ(replay()->replay().outcome(), "");
}

} // namespace
} // namespace yalta::monitor::test
