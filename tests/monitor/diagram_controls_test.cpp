// The operator's controls on the diagram (gui.md §3): the branches of a pending
// alternative on its node, Send on the react box that awaits its event, Redo / Back /
// Terminate on a trapped action, Stop on a running one; clicked with mouse events on the
// view at the buttons' place, they make the same calls as the operator dock.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "monitor/control_button_item.h"
#include "monitor/diagram_controls.h"
#include "tests/monitor/run_fixture.h"

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

class DiagramButtons : public RunFixture {
protected:
    DiagramControls *controls() const { return run()->diagramControls(); }
    // The button, drawn on the node it acts on.
    ControlButtonItem *onNode(const QString &name, const std::string &nodeId) const {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        ControlButtonItem *b = controls()->button(name);
        if (!b || !b->parentItem())
            return nullptr;
        auto *node = qgraphicsitem_cast<editor::diagram::NodeItem *>(b->parentItem());
        return node && node->nodeId() == nodeId ? b : nullptr;
    }
    // A press and release on the view, where the button is drawn.
    void clickOnView(ControlButtonItem *b) const {
        editor::diagram::DiagramView *view = m_window->diagramPane()->view();
        view->ensureVisible(b);
        const QPoint at = view->mapFromScene(b->sceneBoundingRect().center());
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
    }
};

TEST_F(DiagramButtons, anEventAndABranchAreSentFromTheirNodes) {
    start(kClasses + R"((action a aller (effecteur "bras1") (ou (vec 0.2 0 0)) (mode "auto"))
(action b aller (effecteur "bras1") (ou (vec 0 0.2 0)) (mode "auto"))
(plan p (params) (seq (react go_on) (alt 1 (seq (act ActAtom a)) (seq (act ActAtom b)))))
)",
          armWorld());
    EXPECT_FALSE(session()->clock().runToEnd());
    ControlButtonItem *send = onNode(QStringLiteral("event_go_on"), "0.0");
    ASSERT_NE(send, nullptr);
    EXPECT_EQ(controls()->button(QStringLiteral("branch_1_1")), nullptr);
    clickOnView(send);
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done);
    EXPECT_EQ(controls()->button(QStringLiteral("event_go_on")), nullptr);
    ASSERT_NE(onNode(QStringLiteral("branch_1_1"), "0.1"), nullptr);
    ControlButtonItem *second = onNode(QStringLiteral("branch_1_2"), "0.1");
    ASSERT_NE(second, nullptr);
    clickOnView(second);
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1.1.0"), NodeStatus::Done);
    EXPECT_EQ(statusOf("0.1.0.0"), NodeStatus::Skipped);
    EXPECT_TRUE(controls()->buttons().empty());
}

TEST_F(DiagramButtons, aTrappedActionOffersRedoBackAndTerminateOnItsBox) {
    start(kFetch, armWorld("[0.5, 0, 0]", "[]")); // bras1 is not free: take traps
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    ASSERT_NE(onNode(QStringLiteral("redo_take"), "0.1"), nullptr);
    ControlButtonItem *back = onNode(QStringLiteral("back_take"), "0.1");
    ASSERT_NE(back, nullptr);
    EXPECT_FALSE(back->isEnabled()); // a failure, not an interruption
    ControlButtonItem *terminate = onNode(QStringLiteral("terminate_take"), "0.1");
    ASSERT_NE(terminate, nullptr);
    // The row does not overlap: each button starts after the one before.
    EXPECT_GT(terminate->pos().x(), back->pos().x());
    clickOnView(back); // disabled: nothing happens
    EXPECT_FALSE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    clickOnView(terminate);
    EXPECT_TRUE(session()->clock().runToEnd());
}

TEST_F(DiagramButtons, aRunningActionIsStoppedFromItsBoxThenResumedWithBack) {
    start(kFetch, armWorld());
    session()->clock().runUntil(0.4); // on its way on the robot
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    ControlButtonItem *stop = onNode(QStringLiteral("stop_go"), "0.0");
    ASSERT_NE(stop, nullptr);
    clickOnView(stop);
    ASSERT_TRUE(stepUntil([this] { return statusOf("0.0") == NodeStatus::Trapped; }));
    EXPECT_FALSE(session()->clock().runToEnd());
    ControlButtonItem *back = onNode(QStringLiteral("back_go"), "0.0");
    ASSERT_NE(back, nullptr);
    EXPECT_TRUE(back->isEnabled()); // halted on the robot: back resumes it
    clickOnView(back);
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.0"), NodeStatus::Done);
}

} // namespace
} // namespace yalta::monitor::test
