// A backup plan in Run mode (control.md §2: "the operator sees it like any composite
// window"): the rule's backup opens its own window, the operator answers what it waits for
// from the operator panel, and the window shows its end.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "run_fixture.h"

namespace yalta::monitor::test {

namespace {

// Once the arm holds the connector, a plan-wide rule sends it home by the backup plan
// `home`, which first waits for the operator's event `clear`.
const char *kBackupPlan = R"((relation free 1)
(relation holds 2)
(event clear "the way home is clear")
(class aller (kind atomic) (params effecteur ou) (duration 0.5 4)
  (primitive move (effector effecteur) (target ou)))
(class prendre (kind atomic) (params effecteur quoi) (duration 0 5)
  (primitive grasp (effector effecteur) (object quoi))
  (pre (free effecteur)) (effects (add (holds effecteur quoi)) (del (free effecteur))))
(class repli (kind composite)
  (action retour aller (effecteur "bras1") (ou (vec 0 0 0)))
  (body (seq (react clear) (act ActAtom retour))))
(action go aller (effecteur "bras1") (ou (vec 0.5 0 0)))
(action take prendre (effecteur "bras1") (quoi "male"))
(action home repli)
(rule secours (when (holds "bras1" "male")) (then (backup home)))
(plan fetch (params) (seq (act ActAtom go) (act ActAtom take)))
)";

} // namespace

class BackupWindow : public RunFixture {};

TEST_F(BackupWindow, aBackupPlanOpensItsWindowTakesTheOperatorsEventAndShowsItsEnd) {
    start(kBackupPlan, armWorld());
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
