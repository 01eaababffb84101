// Saving a run and continuing it later (gui.md §3 "Checkpoint: save the run, reopen it
// later, and continue"; issue 6 item 7): the report's §4.1 plan, saved mid-run from the
// monitor, reopened from its checkpoint with the world file saved beside it, continues to
// the same end as the uninterrupted run, and the diagram of the checkpoint's residual term
// shows the statuses of the nodes the resumed run reports by their original ids.

#include "control/world_checkpoint.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "tests/monitor/run_fixture.h"

#include <QFileInfo>

namespace yalta::monitor::test {
namespace {

const QString kConnecteurs = QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta");

class RunCheckpoint : public RunFixture {};

TEST_F(RunCheckpoint, aRunSavedMidwayContinuesFromItsCheckpointToTheSameEnd) {
    startFile(kConnecteurs);
    ASSERT_TRUE(session()->clock().runToEnd());
    const double endTime = session()->controller().time();
    const long long endStep = session()->controller().step();
    m_window.reset();

    // Midway: both arms are carrying their connectors to the rendezvous.
    startFile(kConnecteurs);
    session()->clock().runUntil(2.0);
    const std::string checkpoint = m_files.path(QStringLiteral("mid.yalta")).toStdString();
    const Status saved = session()->saveCheckpoint(checkpoint);
    ASSERT_TRUE(saved.ok()) << saved.error();
    const std::string world = control::checkpointWorldFile(checkpoint);
    EXPECT_TRUE(QFileInfo::exists(QString::fromStdString(world)));
    m_window.reset();

    startFile(QString::fromStdString(checkpoint), world);
    ASSERT_EQ(session()->resumed(), exec::ResumeMode::Exact);
    EXPECT_DOUBLE_EQ(session()->controller().time(), 2.0);
    // The moves under way are running on the checkpoint's diagram at once.
    const editor::diagram::DiagramScene &scene = *m_window->diagramPane()->scene();
    int running = 0;
    for (const editor::diagram::NodeItem *item : scene.nodeItems())
        running += item->status() == exec::NodeStatus::Running;
    EXPECT_GT(running, 0);
    ASSERT_TRUE(session()->clock().runToEnd());
    EXPECT_DOUBLE_EQ(session()->controller().time(), endTime);
    EXPECT_EQ(session()->controller().step(), endStep);
    // Every node shown ends done, and the assembly, started after the resume, opened its
    // window on the residual term's act node.
    for (const editor::diagram::NodeItem *item : scene.nodeItems())
        EXPECT_EQ(item->status(), exec::NodeStatus::Done) << item->nodeId();
    const auto &windows = run()->compositeWindows()->windows();
    ASSERT_EQ(windows.size(), 1u);
    EXPECT_TRUE(windows.begin()->second->ended());
}

TEST_F(RunCheckpoint, withAnotherWorldFileTheRunRecovers) {
    startFile(kConnecteurs);
    session()->clock().runUntil(2.0);
    const std::string checkpoint = m_files.path(QStringLiteral("mid.yalta")).toStdString();
    ASSERT_TRUE(session()->saveCheckpoint(checkpoint).ok());
    m_window.reset();
    startFile(QString::fromStdString(checkpoint)); // the embedded world: no saved state
    EXPECT_EQ(session()->resumed(), exec::ResumeMode::Recovery);
}

} // namespace
} // namespace yalta::monitor::test
