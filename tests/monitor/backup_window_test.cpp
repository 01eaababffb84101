// A backup plan in Run mode (control.md §2: "the operator sees it like any composite
// window"): the rule's backup opens its own window, the operator answers what it waits for
// from the operator panel, and the window shows its end.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "run_fixture.h"

namespace yalta::monitor::test {

class BackupWindow : public RunFixture {};

TEST_F(BackupWindow, aBackupPlanOpensItsWindowTakesTheOperatorsEventAndShowsItsEnd) {
    startFile(QStringLiteral(YALTA_SOURCE_DIR "/tests/data/backup_home.yalta"),
              m_files.write(QStringLiteral("w.world.json"), armWorld()).toStdString());
    const QString home = QStringLiteral("home/0.0");
    ASSERT_TRUE(stepUntil([&] { return run()->compositeWindows()->window(home) != nullptr; }));
    CompositeWindow *window = run()->compositeWindows()->window(home);
    EXPECT_FALSE(window->ended());
    // One item per node of the body: the seq, the react and the action.
    EXPECT_EQ(window->scene()->nodeItems().size(), 3u);
    // The backup waits for `clear`; the operator panel offers it.
    ASSERT_TRUE(stepUntil([&] { return button(QStringLiteral("event_clear")) != nullptr; }));
    ASSERT_TRUE(click(QStringLiteral("event_clear")));
    ASSERT_TRUE(stepUntil([&] { return session()->controller().completed(); }));
    EXPECT_TRUE(window->ended());
    editor::diagram::NodeItem *retour = window->scene()->nodeItem("0.1");
    ASSERT_NE(retour, nullptr);
    EXPECT_EQ(retour->status(), exec::NodeStatus::Done);
    EXPECT_EQ(session()->stateText(), QStringLiteral("completed"));
}

} // namespace yalta::monitor::test
