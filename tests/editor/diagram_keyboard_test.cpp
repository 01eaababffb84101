// The keyboard on the diagram: arrow keys between boxes, Alt+Up and Alt+Down reordering
// an instruction, and the Insert menu's shortcuts inserting at the selection.

#include "editor/diagram/box_navigation.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram_keyboard.h"
#include "editor/palette_dock.h"
#include "editor/plan_document.h"
#include "lang/printer.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

class DiagramKeyboardTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")).ok());
        m_scene.showPlan(m_document.program());
        QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                         [this] { m_scene.showPlan(m_document.program()); });
        // As in the main window: the Insert menu on the menu bar, the moves on the view.
        m_window.setCentralWidget(&m_view);
        m_window.menuBar()->addMenu(m_dock.insertMenu());
        m_view.addActions({m_keyboard.moveUpAction(), m_keyboard.moveDownAction(),
                           m_keyboard.moveBranchLeftAction(), m_keyboard.moveBranchRightAction()});
        m_window.resize(900, 700);
        m_window.show();
        m_window.activateWindow();
        m_view.setFocus();
        ASSERT_TRUE(QTest::qWaitForWindowActive(&m_window));
    }

    std::string printed(const std::string &id) const {
        return lang::printNode(*m_document.findNode(id));
    }
    std::vector<std::string> selected() const { return m_scene.selectedIds(); }

    PlanDocument m_document;
    diagram::DiagramScene m_scene;
    QMainWindow m_window;
    diagram::DiagramView &m_view = *new diagram::DiagramView(&m_scene, &m_window);
    DiagramKeyboard m_keyboard{&m_document, &m_scene, &m_view};
    PaletteDock m_dock{&m_document, &m_scene};
};

TEST_F(DiagramKeyboardTest, ArrowKeysGoToTheNeighbouringBox) {
    m_scene.selectIds({"0.0.0.0"}); // act1
    QTest::keyClick(&m_view, Qt::Key_Down);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.0.1"}); // act2
    QTest::keyClick(&m_view, Qt::Key_Right);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.1.1"}); // act4, beside it
    QTest::keyClick(&m_view, Qt::Key_Up);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.1.0"}); // act3
    QTest::keyClick(&m_view, Qt::Key_Left);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.0.0"}); // act1
    QTest::keyClick(&m_view, Qt::Key_Up);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0"}); // the par
    // Nothing that way: the selection stays.
    QTest::keyClick(&m_view, Qt::Key_Up);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0"});
    m_scene.selectIds({});
    QTest::keyClick(&m_view, Qt::Key_Down);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0"}); // the plan's first box
    EXPECT_EQ(m_document.undoStack()->count(), 0);          // navigation edits nothing
}

TEST_F(DiagramKeyboardTest, AltUpAndAltDownReorderTheSelectedInstruction) {
    const std::string original = m_document.text();
    m_scene.selectIds({"0.0.2.1"}); // act6
    QTest::keyClick(&m_view, Qt::Key_Up, Qt::AltModifier);
    EXPECT_EQ(printed("0.0.2"), "(seq (act ActAtom act6) (act ActAtom act5))");
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.2.0"});
    // At the top of its seq: nothing moves.
    QTest::keyClick(&m_view, Qt::Key_Up, Qt::AltModifier);
    EXPECT_EQ(m_document.undoStack()->count(), 1);
    QTest::keyClick(&m_view, Qt::Key_Down, Qt::AltModifier);
    EXPECT_EQ(m_document.text(), original);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.2.1"});
    EXPECT_EQ(m_document.undoStack()->count(), 2);
    m_document.undoStack()->undo();
    EXPECT_EQ(printed("0.0.2"), "(seq (act ActAtom act6) (act ActAtom act5))");
    // A branch is not an instruction: the actions are disabled.
    m_scene.selectIds({"0.0.1"});
    EXPECT_FALSE(m_keyboard.moveUpAction()->isEnabled());
    EXPECT_FALSE(m_keyboard.moveSelection(+1));
}

TEST_F(DiagramKeyboardTest, AltLeftAndAltRightReorderTheSelectedBranch) {
    const std::string original = m_document.text();
    const std::string second = printed("0.0.1");
    m_scene.selectIds({"0.0.1"}); // the par's second branch
    EXPECT_TRUE(m_keyboard.moveBranchLeftAction()->isEnabled());
    QTest::keyClick(&m_view, Qt::Key_Left, Qt::AltModifier);
    EXPECT_EQ(printed("0.0.0"), second);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.0"});
    // The first branch goes no further left.
    QTest::keyClick(&m_view, Qt::Key_Left, Qt::AltModifier);
    EXPECT_EQ(m_document.undoStack()->count(), 1);
    QTest::keyClick(&m_view, Qt::Key_Right, Qt::AltModifier);
    EXPECT_EQ(m_document.text(), original);
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.1"});
    // An instruction is no branch.
    m_scene.selectIds({"0.0.1.0"});
    EXPECT_FALSE(m_keyboard.moveBranchRightAction()->isEnabled());
    EXPECT_FALSE(m_keyboard.moveBranch(+1));
}

TEST_F(DiagramKeyboardTest, EveryConstructAndClassHasAnInsertShortcut) {
    QStringList withShortcut;
    for (QAction *action : m_dock.insertMenu()->actions())
        if (!action->shortcut().isEmpty())
            withShortcut << action->text();
    EXPECT_EQ(withShortcut, (QStringList{"par", "cond", "alt", "tq", "react", "nothing", "step",
                                         QStringLiteral("Choose from the &Palette…")}));

    m_scene.selectIds({"0.0.0.0"}); // act1
    QTest::keyClick(&m_view, Qt::Key_P, Qt::ControlModifier | Qt::AltModifier);
    EXPECT_EQ(printed("0.0.0.1"), "(par none (seq nothing) (seq nothing))");
    EXPECT_EQ(selected(), std::vector<std::string>{"0.0.0.1"});
    QTest::keyClick(&m_view, Qt::Key_1, Qt::ControlModifier | Qt::AltModifier); // step
    EXPECT_EQ(printed("0.0.0.2"), "(act ActAtom step_1)");
    EXPECT_EQ(m_document.undoStack()->count(), 2);
}

TEST(BoxNavigationTest, NoNeighbourForABadStart) {
    diagram::DiagramLayout layout;
    EXPECT_EQ(diagram::neighbourBox(layout, 0, diagram::Direction::Down), -1);
    EXPECT_EQ(diagram::neighbourBox(layout, -1, diagram::Direction::Up), -1);
}

} // namespace
} // namespace yalta::editor
