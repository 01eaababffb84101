// Drag and drop on the diagram through synthesised drag events: the insertion points
// shown, a palette entry dropped on an arrow, a node moved by a drop, a refused move.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/insertion_marks_item.h"
#include "editor/diagram/node_item.h"
#include "editor/drop_controller.h"
#include "editor/palette_dock.h"
#include "editor/palette_list.h"
#include "editor/plan_document.h"
#include "lang/printer.h"

#include <QApplication>
#include <QDropEvent>
#include <QMimeData>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

using Kind = commands::InsertionTarget::Kind;

class DropControllerTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")).ok());
        m_scene.showPlan(m_document.program());
        QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                         [this] { m_scene.showPlan(m_document.program()); });
        m_view.resize(900, 700);
        m_dock.acceptDropsOn(&m_view);
        m_view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_view));
        m_view.setZoom(1.0);
        m_view.centerOn(m_scene.nodeItem("0.0")->box().rect.center());
    }

    // Where the point of this target is on the screen, for a drop of data.
    QPoint viewPosOf(const commands::InsertionTarget &target, const std::string &moved) const {
        for (const diagram::InsertionPoint &point : m_dock.dropController()->targetsFor(moved))
            if (point.target == target)
                return m_view.mapFromScene(point.at);
        ADD_FAILURE() << "no insertion point in " << target.containerId;
        return {};
    }

    // Enter, move to the point, drop: what Qt delivers during a drag.
    bool dragAndDrop(QMimeData *data, QPoint at, Qt::DropAction action) {
        QDragEnterEvent enter(at + QPoint(40, 40), action, data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_view.viewport(), &enter);
        EXPECT_TRUE(enter.isAccepted());
        QDragMoveEvent move(at, action, data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_view.viewport(), &move);
        m_shownWhileDragging = m_dock.dropController()->shownTargets().size();
        m_highlightedWhileDragging = m_dock.dropController()->highlighted();
        m_marksInScene = false;
        for (QGraphicsItem *item : m_scene.items())
            m_marksInScene |= item->type() == diagram::InsertionMarksItem::Type;
        QDropEvent drop(QPointF(at), action, data, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_view.viewport(), &drop);
        return drop.isAccepted();
    }

    QMimeData *paletteEntry(const QString &name) const {
        const QList<QListWidgetItem *> entry = m_dock.list()->findItems(name, Qt::MatchExactly);
        EXPECT_EQ(entry.size(), 1);
        return static_cast<PaletteList *>(m_dock.list())->mimeData({entry.front()});
    }

    static QMimeData *nodeDrag(const std::string &id) {
        auto *data = new QMimeData;
        data->setData(QString::fromLatin1(DropController::kNodeMimeType),
                      QByteArray::fromStdString(id));
        return data;
    }

    std::string printed(const std::string &id) const {
        return lang::printNode(*m_document.findNode(id));
    }

    PlanDocument m_document;
    diagram::DiagramScene m_scene;
    diagram::DiagramView m_view{&m_scene};
    PaletteDock m_dock{&m_document, &m_scene};
    std::size_t m_shownWhileDragging = 0;
    int m_highlightedWhileDragging = -1;
    bool m_marksInScene = false;
};

TEST_F(DropControllerTest, APaletteEntryDroppedOnAnArrowGoesExactlyThere) {
    const std::string original = m_document.text();
    const commands::InsertionTarget between{Kind::Instruction, "0.0.1", 1}; // act3 -> act4
    QMimeData *data = paletteEntry(QStringLiteral("react"));
    const bool accepted = dragAndDrop(data, viewPosOf(between, {}), Qt::CopyAction);
    delete data;

    EXPECT_TRUE(accepted);
    EXPECT_EQ(m_shownWhileDragging, 15u); // every point of the plan
    ASSERT_GE(m_highlightedWhileDragging, 0);
    EXPECT_TRUE(m_marksInScene);
    // No event is declared: the react names a placeholder the checker points at.
    EXPECT_EQ(printed("0.0.1"), "(seq (act ActAtom act3) (react event) (act ActAtom act4))");
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.0.1.1"});
    // The marks leave the scene with the drop; one undo step.
    EXPECT_EQ(static_cast<std::size_t>(m_scene.items().size()),
              m_scene.nodeItems().size() + m_scene.syncItems().size());
    EXPECT_EQ(m_document.undoStack()->count(), 1);
    m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);
}

TEST_F(DropControllerTest, AClassDroppedOnABranchSlotMakesANewBranch) {
    QMimeData *data = paletteEntry(QStringLiteral("step"));
    EXPECT_TRUE(dragAndDrop(data, viewPosOf({Kind::Branch, "0.0", 3}, {}), Qt::CopyAction));
    delete data;
    EXPECT_EQ(m_document.findNode("0.0")->children.size(), 4u);
    EXPECT_EQ(printed("0.0.3"), "(seq (act ActAtom step_1))");
    EXPECT_EQ(m_document.undoStack()->count(), 1);
}

TEST_F(DropControllerTest, ANodeDroppedOnAPointMovesThereAsOneCommand) {
    const std::string original = m_document.text();
    QMimeData *data = nodeDrag("0.0.0.1"); // act2, into a new branch of its par
    // Its own place and the places inside it are not offered.
    const std::vector<diagram::InsertionPoint> offered =
        m_dock.dropController()->targetsFor("0.0.0.1");
    EXPECT_EQ(offered.size(), 15u - 2u);
    const bool accepted =
        dragAndDrop(data, viewPosOf({Kind::Branch, "0.0", 3}, "0.0.0.1"), Qt::MoveAction);
    delete data;

    EXPECT_TRUE(accepted);
    EXPECT_EQ(m_shownWhileDragging, 13u);
    EXPECT_EQ(printed("0.0.0"), "(seq (act ActAtom act1))");
    EXPECT_EQ(printed("0.0.3"), "(seq (act ActAtom act2))");
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.0.3.0"});
    const std::string moved = m_document.text();
    ASSERT_EQ(m_document.undoStack()->count(), 1);
    m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);
    m_document.undoStack()->redo();
    EXPECT_EQ(m_document.text(), moved);
}

TEST_F(DropControllerTest, ARefusedMoveSaysWhyAndChangesNothing) {
    const std::string original = m_document.text();
    QSignalSpy refused(m_dock.dropController(), &DropController::refused);
    QMimeData *data = nodeDrag("0.0.0.0"); // act1 after the par: (before act1 act5) breaks
    const bool accepted =
        dragAndDrop(data, viewPosOf({Kind::Instruction, "0", 1}, "0.0.0.0"), Qt::MoveAction);
    delete data;
    EXPECT_FALSE(accepted);
    ASSERT_EQ(refused.count(), 1);
    EXPECT_TRUE(refused.front().front().toString().contains(QStringLiteral("before act1 act5")));
    EXPECT_EQ(m_document.text(), original);
    EXPECT_EQ(m_document.undoStack()->count(), 0);
}

TEST_F(DropControllerTest, ANodeDroppedAwayFromEveryPointGoesNowhere) {
    const std::string original = m_document.text();
    QMimeData *data = nodeDrag("0.0.0.0");
    // The middle of act4's box is far from every insertion point.
    const bool accepted =
        dragAndDrop(data, m_view.mapFromScene(m_scene.nodeItem("0.0.1.1")->box().rect.center()),
                    Qt::MoveAction);
    delete data;
    EXPECT_FALSE(accepted);
    EXPECT_EQ(m_highlightedWhileDragging, -1);
    EXPECT_EQ(m_document.text(), original);
}

} // namespace
} // namespace yalta::editor
