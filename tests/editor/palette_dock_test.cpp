#include "editor/commands/add_instance_command.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/palette_dock.h"
#include "editor/palette_list.h"
#include "editor/plan_document.h"
#include "lang/printer.h"

#include <QAction>
#include <QApplication>
#include <QDropEvent>
#include <QListWidget>
#include <QMenu>
#include <QMimeData>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

class PaletteDockTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")).ok());
        m_scene.showPlan(m_document.program());
        QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                         [this] { m_scene.showPlan(m_document.program()); });
    }

    PlanDocument m_document;
    diagram::DiagramScene m_scene;
    PaletteDock m_dock{&m_document, &m_scene};
};

TEST_F(PaletteDockTest, ListsTheConstructsAndTheClasses) {
    QStringList entries;
    for (int i = 0; i < m_dock.list()->count(); ++i)
        entries << m_dock.list()->item(i)->text();
    EXPECT_EQ(entries, (QStringList{"par", "cond", "alt", "tq", "react", "nothing", "step"}));
}

TEST_F(PaletteDockTest, InsertsAConstructAfterTheSelectedInstruction) {
    const std::string original = m_document.text();
    m_scene.selectIds({"0.0.0.0"}); // act1
    ASSERT_TRUE(m_dock.insert(QStringLiteral("par")));
    const lang::Node *par = m_document.findNode("0.0.0.1");
    ASSERT_NE(par, nullptr);
    EXPECT_EQ(lang::printNode(*par), "(par none (seq nothing) (seq nothing))");
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.0.0.1"});
    m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);
}

TEST_F(PaletteDockTest, AClassBecomesANewInstanceAndItsActInOneStep) {
    const std::string original = m_document.text();
    m_scene.selectIds({"0.0.2"}); // the third branch: at its end
    m_dock.list()->setCurrentRow(6);
    QTest::keyClick(m_dock.list(), Qt::Key_Return);

    EXPECT_NE(m_document.program().findAction("step_1"), nullptr);
    EXPECT_EQ(lang::printNode(*m_document.findNode("0.0.2")),
              "(seq (act ActAtom act5) (act ActAtom act6) (act ActAtom step_1))");
    EXPECT_EQ(m_document.errorCount(), 0);
    EXPECT_EQ(m_document.undoStack()->count(), 1);
    m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);
}

// issue 18: a selected `nothing` is a placeholder; the inserted entry takes its place.
TEST_F(PaletteDockTest, InsertingWithANothingSelectedReplacesIt) {
    m_scene.selectIds({"0.0.0.0"}); // act1
    ASSERT_TRUE(m_dock.insert(QStringLiteral("nothing")));
    ASSERT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.0.0.1"});
    const std::string withNothing = m_document.text();
    const std::size_t count = m_document.findNode("0.0.0")->children.size();

    ASSERT_TRUE(m_dock.insert(QStringLiteral("par")));

    EXPECT_EQ(m_document.findNode("0.0.0")->children.size(), count);
    EXPECT_EQ(m_document.findNode("0.0.0.1")->kind, lang::NodeKind::Par);
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.0.0.1"});
    m_document.undoStack()->undo(); // one step
    EXPECT_EQ(m_document.text(), withNothing);
}

// issue 18: a new cond has a condition branch and `otherwise`, and no warning of its own.
TEST_F(PaletteDockTest, ANewCondStartsWithAConditionAndOtherwise) {
    ASSERT_TRUE(m_document.program().conditions.empty());
    const int warnings = m_document.warningCount();
    m_scene.selectIds({"0.0.0.0"});
    ASSERT_TRUE(m_dock.insert(QStringLiteral("cond")));
    const lang::Node *cond = m_document.findNode("0.0.0.1");
    ASSERT_NE(cond, nullptr);
    ASSERT_EQ(cond->guards.size(), 2u);
    EXPECT_FALSE(cond->guards[0].isOtherwise());
    EXPECT_TRUE(cond->guards[1].isOtherwise());
    EXPECT_EQ(m_document.warningCount(), warnings);
    EXPECT_EQ(m_document.errorCount(), 0);
    EXPECT_EQ(m_document.undoStack()->count(), 1);
}

TEST_F(PaletteDockTest, AltNumbersAreFresh) {
    ASSERT_TRUE(m_dock.insert(QStringLiteral("alt")));
    ASSERT_TRUE(m_dock.insert(QStringLiteral("alt")));
    EXPECT_EQ(m_document.findNode("0.1")->name.text, "1");
    EXPECT_EQ(m_document.findNode("0.2")->name.text, "2");
    EXPECT_FALSE(m_dock.insert(QStringLiteral("no_such_class")));
}

TEST_F(PaletteDockTest, AnEntryDroppedOnANodeGoesAfterIt) {
    diagram::DiagramView view(&m_scene);
    view.resize(800, 600);
    m_dock.acceptDropsOn(&view);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.setZoom(1.0);
    view.centerOn(m_scene.nodeItem("0.0.1.0")->box().rect.center()); // act3
    const QPoint target = view.mapFromScene(m_scene.nodeItem("0.0.1.0")->box().rect.center());

    // What dragging "nothing" out of the palette carries.
    const QList<QListWidgetItem *> entry =
        m_dock.list()->findItems(QStringLiteral("nothing"), Qt::MatchExactly);
    ASSERT_EQ(entry.size(), 1);
    QMimeData *data = static_cast<PaletteList *>(m_dock.list())->mimeData({entry.front()});
    ASSERT_NE(data, nullptr);
    EXPECT_EQ(data->text(), QStringLiteral("nothing"));
    // Qt delivers a drop only to the widget that accepted the drag's entry.
    QDragEnterEvent enter(target, Qt::CopyAction, data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view.viewport(), &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(target), Qt::CopyAction, data, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view.viewport(), &drop);
    delete data;

    EXPECT_TRUE(drop.isAccepted());
    EXPECT_EQ(lang::printNode(*m_document.findNode("0.0.1")),
              "(seq (act ActAtom act3) nothing (act ActAtom act4))");
}

// Issue 15: an edit changes only the rows (and Insert menu actions) it alters. A construct
// inserted into the term leaves every row as it was; a new unused instance is one new row.
TEST_F(PaletteDockTest, AnEditLeavesTheRowsItDoesNotAlterUntouched) {
    QListWidget &list = *m_dock.list();
    std::vector<QListWidgetItem *> rows;
    for (int i = 0; i < list.count(); ++i)
        rows.push_back(list.item(i));
    const QList<QAction *> actions = m_dock.insertMenu()->actions();
    QList<QAction *> entryActions; // the separators are the menu's, made anew
    for (QAction *action : actions)
        if (!action->isSeparator())
            entryActions << action;

    m_scene.selectIds({"0.0.0.0"}); // act1
    ASSERT_TRUE(m_dock.insert(QStringLiteral("nothing")));
    ASSERT_EQ(list.count(), static_cast<int>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
        EXPECT_EQ(list.item(static_cast<int>(i)), rows[i]) << i;
    EXPECT_EQ(m_dock.insertMenu()->actions(), actions);

    lang::ActionDecl spare;
    spare.name.text = "spare";
    spare.className.text = "step";
    m_document.undoStack()->push(new commands::AddInstanceCommand(&m_document, spare));
    ASSERT_EQ(list.count(), static_cast<int>(rows.size()) + 1);
    for (std::size_t i = 0; i < rows.size(); ++i)
        EXPECT_EQ(list.item(static_cast<int>(i)), rows[i]) << i;
    EXPECT_EQ(list.item(list.count() - 1)->text(), QStringLiteral("spare"));
    const QList<QAction *> more = m_dock.insertMenu()->actions();
    for (QAction *action : entryActions)
        EXPECT_TRUE(more.contains(action)) << action->text().toStdString();
    QAction *spareAction = m_dock.findChild<QAction *>(QStringLiteral("insert_spare"));
    ASSERT_NE(spareAction, nullptr);
    EXPECT_TRUE(more.contains(spareAction));
    EXPECT_EQ(spareAction->shortcut(), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_2));

    m_document.undoStack()->undo();
    EXPECT_EQ(list.count(), static_cast<int>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
        EXPECT_EQ(list.item(static_cast<int>(i)), rows[i]) << i;
}

} // namespace
} // namespace yalta::editor
