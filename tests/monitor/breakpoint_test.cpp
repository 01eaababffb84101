// Breakpoints on nodes (gui.md §3, issue 6 item 7): toggled on the selected node (F9, the
// diagram's context menu), drawn on it and listed; the live run, playing on its timer,
// pauses after the reaction in which such a node starts running or traps; removed from
// the list, the run goes on to its end.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "monitor/breakpoint_dock.h"
#include "monitor/breakpoint_mark_item.h"
#include "monitor/breakpoint_tool.h"
#include "monitor/breakpoints.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "tests/monitor/run_fixture.h"

#include <QAction>
#include <QEventLoop>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QTimer>

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

const QString kConnecteurs = QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta");
const std::string kAssembly = "0.1"; // the composite assemblage, after both fetches

bool marked(const editor::diagram::DiagramScene &scene, const std::string &id) {
    const editor::diagram::NodeItem *item = scene.nodeItem(id);
    if (!item)
        return false;
    for (const QGraphicsItem *child : item->childItems())
        if (dynamic_cast<const BreakpointMarkItem *>(child))
            return true;
    return false;
}

class BreakpointsInRunMode : public RunFixture {
protected:
    BreakpointTool *tool() const { return run()->breakpointTool(); }
    editor::diagram::DiagramScene *scene() const { return m_window->diagramPane()->scene(); }
    // Plays on the timer, as fast as possible, until the clock stops (a breakpoint, the
    // end, or the operator's turn). The timeout only keeps a broken run from hanging.
    void playUntilPaused() {
        QEventLoop loop;
        QObject::connect(session(), &RunSession::stateChanged, &loop, [&] {
            if (!session()->clock().playing())
                loop.quit();
        });
        QTimer::singleShot(60000, &loop, &QEventLoop::quit);
        session()->clock().setSpeed(RunClock::kFastest);
        session()->clock().play();
        if (session()->clock().playing())
            loop.exec();
    }
};

TEST_F(BreakpointsInRunMode, theRunPausesWhenTheNodeStartsAndGoesOnOnceRemoved) {
    startFile(kConnecteurs);
    QSignalSpy hits(tool()->breakpoints(), &Breakpoints::hit);
    scene()->selectIds({kAssembly});
    EXPECT_EQ(tool()->toggleAction()->shortcut(), QKeySequence(Qt::Key_F9));
    EXPECT_TRUE(m_window->diagramPane()->view()->actions().contains(tool()->toggleAction()));
    tool()->toggleAction()->trigger();
    EXPECT_TRUE(tool()->breakpoints()->contains(QString::fromStdString(kAssembly)));
    EXPECT_TRUE(marked(*scene(), kAssembly));
    EXPECT_FALSE(marked(*scene(), "0.0"));
    ASSERT_EQ(tool()->dock()->list()->count(), 1);
    EXPECT_TRUE(tool()->dock()->list()->item(0)->text().startsWith(QStringLiteral("assemblage")));

    playUntilPaused();
    ASSERT_EQ(hits.count(), 1);
    EXPECT_EQ(hits.at(0).at(0).toString(), QString::fromStdString(kAssembly));
    EXPECT_FALSE(session()->clock().playing());
    EXPECT_FALSE(session()->completed());
    EXPECT_EQ(statusOf(kAssembly), NodeStatus::Running);
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done); // the fetches ran to their end first
    EXPECT_TRUE(tool()->dock()->hitLabel()->text().contains(QStringLiteral("running")));

    // Removed from the list: the mark goes and the run plays on to its end.
    QTest::mouseClick(tool()->dock()->removeButton(), Qt::LeftButton);
    EXPECT_EQ(tool()->dock()->list()->count(), 0);
    EXPECT_FALSE(marked(*scene(), kAssembly));
    playUntilPaused();
    EXPECT_TRUE(session()->completed());
    EXPECT_EQ(hits.count(), 1);
}

TEST_F(BreakpointsInRunMode, aBreakpointInsideACompositeWindowPausesThere) {
    startFile(kConnecteurs);
    // Up to the assembly's start, where its window opens; then a breakpoint on the last
    // action of its body, selected in that window.
    tool()->breakpoints()->toggle(QString::fromStdString(kAssembly));
    playUntilPaused();
    CompositeWindow *assembly =
        run()->compositeWindows()->window(QString::fromStdString(kAssembly));
    ASSERT_NE(assembly, nullptr);
    tool()->breakpoints()->toggle(QString::fromStdString(kAssembly));
    const std::string last = assembly->scene()->nodeItems().back()->nodeId();
    const QString runId = QString::fromStdString(kAssembly + ":" + last);
    tool()->breakpoints()->toggle(runId);
    EXPECT_TRUE(marked(*assembly->scene(), last));
    EXPECT_FALSE(marked(*scene(), last)); // the main plan's node of that id is not it
    QSignalSpy hits(tool()->breakpoints(), &Breakpoints::hit);
    playUntilPaused();
    ASSERT_EQ(hits.count(), 1);
    EXPECT_EQ(hits.at(0).at(0).toString(), runId);
    EXPECT_EQ(statusOf(runId.toStdString()), NodeStatus::Running);
    EXPECT_FALSE(session()->completed());
}

TEST_F(BreakpointsInRunMode, theRunPausesWhenTheNodeTraps) {
    // bras1 is not free: take's precondition fails and it traps without running.
    const std::string plan =
        kClasses + R"((action go aller (effecteur "bras1") (ou (vec 0.5 0 0)) (mode "auto"))
(action take prendre (effecteur "bras1") (quoi "male") (mode "auto"))
(plan fetch (params) (seq (act ActAtom go) (act ActAtom take)))
)";
    start(plan, armWorld("[0.5, 0, 0]", "[]"));
    QSignalSpy hits(tool()->breakpoints(), &Breakpoints::hit);
    tool()->breakpoints()->toggle(QStringLiteral("0.1"));
    playUntilPaused();
    ASSERT_EQ(hits.count(), 1);
    EXPECT_EQ(hits.at(0).at(0).toString(), QStringLiteral("0.1"));
    EXPECT_EQ(hits.at(0).at(1).value<NodeStatus>(), NodeStatus::Trapped);
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    EXPECT_TRUE(tool()->dock()->hitLabel()->text().contains(QStringLiteral("take")));
}

} // namespace
} // namespace yalta::monitor::test
