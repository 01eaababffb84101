// Online modification from the GUI (gui.md §3 "Edit running plan", semantics.md §9): an
// edit of a pending branch is applied and runs; an edit of a done or running node is
// refused with the node and its status; cancel gives the document the running plan back.

#include "app/studio/main_window.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "lang/printer.h"
#include "monitor/online_edit.h"
#include "tests/monitor/run_fixture.h"

#include <QAction>
#include <QUndoStack>

namespace yalta::monitor::test {
namespace {

// Three timed steps in a row (no primitive: each ends after its nominal duration), and two
// instances the plan does not use yet.
const char *const kDeclarations = R"((class step (kind atomic) (duration 1 1))
(action a step)
(action b step)
(action c step)
(action d step)
(action e step)
)";

std::string planWith(const std::string &body) {
    return std::string(kDeclarations) + "(plan p (params) (seq " + body + "))\n";
}

class OnlineEditing : public RunFixture {
protected:
    void SetUp() override {
        start(planWith("(act ActAtom a) (act ActAtom b) (act ActAtom c)"));
        session()->clock().runUntil(0.5); // a runs, b and c are pending
        ASSERT_EQ(statusOf("0.0"), exec::NodeStatus::Running);
        m_edit = m_window->findChild<QAction *>(QStringLiteral("editRunAction"));
        m_apply = m_window->findChild<QAction *>(QStringLiteral("applyRunEditAction"));
        ASSERT_NE(m_edit, nullptr);
        ASSERT_NE(m_apply, nullptr);
        ASSERT_TRUE(m_edit->isEnabled());
        EXPECT_FALSE(m_apply->isEnabled());
    }
    editor::PlanDocument *document() const { return m_window->document(); }
    OnlineEdit *onlineEdit() const { return m_window->findChild<OnlineEdit *>(); }
    // The editor's own text command: what Apply Text does.
    void editTo(const std::string &body) { document()->replaceText(planWith(body)); }
    double opacityOf(const std::string &id) const {
        return m_window->diagramPane()->scene()->nodeItem(id)->opacity();
    }

    QAction *m_edit = nullptr;
    QAction *m_apply = nullptr;
};

} // namespace

TEST_F(OnlineEditing, anEditOfAPendingBranchIsAppliedAndRuns) {
    m_edit->trigger();
    ASSERT_TRUE(m_edit->isChecked());
    EXPECT_TRUE(m_apply->isEnabled());
    EXPECT_FALSE(session()->clock().playing());
    // The running action is greyed and locked; the pending ones are not.
    EXPECT_LT(opacityOf("0.0"), 1.0);
    EXPECT_EQ(opacityOf("0.2"), 1.0);
    // c, still pending, becomes d and e side by side.
    editTo("(act ActAtom a) (act ActAtom b) (par none (seq (act ActAtom d)) (seq (act ActAtom "
           "e)))");
    EXPECT_LT(opacityOf("0.0"), 1.0); // still after the re-layout
    const Result<std::string> applied = onlineEdit()->apply();
    ASSERT_TRUE(applied.ok()) << applied.error();
    EXPECT_EQ(applied.value(), "node 0.2 replaced");
    EXPECT_FALSE(m_edit->isChecked());
    EXPECT_EQ(opacityOf("0.0"), 1.0);
    ASSERT_TRUE(session()->clock().runToEnd());
    for (const char *id : {"0.0", "0.1", "0.2", "0.2.0.0", "0.2.1.0"})
        EXPECT_EQ(statusOf(id), exec::NodeStatus::Done) << id;
    EXPECT_EQ(session()->controller().time(), 3.0);
    // The diagram shows the edited plan with its statuses.
    EXPECT_EQ(m_window->diagramPane()->scene()->nodeItem("0.2.1.0")->status(),
              exec::NodeStatus::Done);
}

TEST_F(OnlineEditing, anEditOfARunningNodeIsRefusedWithItsStatus) {
    m_edit->trigger();
    editTo("(act ActAtom d) (act ActAtom b) (act ActAtom c)");
    const Result<std::string> applied = onlineEdit()->apply();
    ASSERT_FALSE(applied.ok());
    EXPECT_NE(applied.error().find("node 0.0 is running"), std::string::npos) << applied.error();
    EXPECT_TRUE(m_edit->isChecked()); // the user may correct the edit
    // Cancel: the document is the running plan again, and the run goes on unchanged.
    m_edit->trigger();
    EXPECT_FALSE(m_edit->isChecked());
    EXPECT_EQ(lang::print(document()->program()), lang::print(session()->program()));
    ASSERT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(session()->controller().time(), 3.0);
}

TEST_F(OnlineEditing, anEditOfADoneNodeIsRefusedAndNewDeclarationsToo) {
    session()->clock().runUntil(1.5); // a done, b running
    ASSERT_EQ(statusOf("0.0"), exec::NodeStatus::Done);
    m_edit->trigger();
    editTo("(act ActAtom e) (act ActAtom b) (act ActAtom c)");
    Result<std::string> applied = onlineEdit()->apply();
    ASSERT_FALSE(applied.ok());
    EXPECT_NE(applied.error().find("node 0.0 is done"), std::string::npos) << applied.error();
    // A new declaration is no online edit of the term.
    document()->replaceText(std::string(kDeclarations) + "(action f step)\n"
                            + "(plan p (params) (seq (act ActAtom a) (act ActAtom b) "
                              "(act ActAtom f)))\n");
    applied = onlineEdit()->apply();
    ASSERT_FALSE(applied.ok());
    EXPECT_NE(applied.error().find("declarations changed"), std::string::npos) << applied.error();
}

} // namespace yalta::monitor::test
