// The diagram after an edit (issue 15, item 4): the subtrees the edit does not touch keep
// their items as they were (the same NodeItem, the same box), those it displaces keep
// their items moved by one amount, and the scene is the one a whole layout would make.

#include "editor/commands/delete_node_command.h"
#include "editor/commands/insert_nodes_command.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/layout_engine.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram/sync_item.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "tests/editor/nested_plan.h"
#include "tests/editor/plan_files.h"

#include <QUndoStack>
#include <gtest/gtest.h>
#include <map>

namespace yalta::editor::diagram {
namespace {

bool within(const std::string &id, const std::string &root) {
    return id == root || (id.size() > root.size() && id.compare(0, root.size(), root) == 0
                          && id[root.size()] == '.');
}

struct Shown {
    NodeItem *item = nullptr;
    NodeBox box;
};

// Six pars one under the other, each of five branches; the edits go into the third.
class DiagramEditItemsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_document.load(m_files.write(QStringLiteral("nested.yalta"), test::nestedPlan(6)))
                .ok());
        ASSERT_EQ(m_document.errorCount(), 0) << m_document.firstError();
        m_before = shown();
        ASSERT_GT(m_before.size(), 100u);
    }

    std::map<std::string, Shown> shown() const {
        std::map<std::string, Shown> items;
        for (NodeItem *item : m_pane.scene()->nodeItems())
            items[item->nodeId()] = {item, item->box()};
        return items;
    }

    // The scene's layout is the whole layout of the document's plan.
    void expectTheWholeLayout() const {
        LayoutEngine engine(m_pane.scene()->style());
        EXPECT_TRUE(m_pane.scene()->diagramLayout() == engine.layoutPlan(m_document.program()));
        const DiagramLayout &layout = m_pane.scene()->diagramLayout();
        ASSERT_EQ(m_pane.scene()->nodeItems().size(), layout.boxes.size());
        for (std::size_t i = 0; i < layout.boxes.size(); ++i)
            EXPECT_EQ(m_pane.scene()->nodeItems()[i]->box(), layout.boxes[i]);
        ASSERT_EQ(m_pane.scene()->syncItems().size(), layout.syncs.size());
    }

    void insertInto(const std::string &seq, int index) {
        lang::Node act;
        act.kind = lang::NodeKind::Act;
        act.name.text = "a3";
        m_document.undoStack()->push(
            new commands::InsertNodesCommand(&m_document, seq, index, {act}));
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    DiagramPane m_pane{&m_document};
    std::map<std::string, Shown> m_before;
};

TEST_F(DiagramEditItemsTest, anInsertLeavesTheEarlierSubtreesAloneAndMovesTheLaterOnesAsOne) {
    insertInto("0.2.0", 1);
    expectTheWholeLayout();
    // Drawn anew: the changed branch (its 12 boxes and the one inserted) and its two
    // ancestors; the other 353 boxes were moved or kept.
    EXPECT_EQ(m_pane.scene()->boxesDrawn(), 15u);
    EXPECT_EQ(m_pane.scene()->diagramLayout().boxes.size(), 368u);
    const std::map<std::string, Shown> after = shown();

    int untouched = 0, moved = 0;
    std::optional<QPointF> by;
    for (const auto &[id, was] : m_before) {
        if (within(id, "0.0") || within(id, "0.1")) {
            // Before the edit point: the same item, the same box, no new geometry.
            ASSERT_TRUE(after.count(id)) << id;
            EXPECT_EQ(after.at(id).item, was.item) << id;
            EXPECT_EQ(after.at(id).box, was.box) << id;
            ++untouched;
        } else if (within(id, "0.3") || within(id, "0.4") || within(id, "0.5")) {
            // After it: the same item, its box moved down by what the par grew.
            ASSERT_TRUE(after.count(id)) << id;
            EXPECT_EQ(after.at(id).item, was.item) << id;
            const QPointF step = after.at(id).box.rect.topLeft() - was.box.rect.topLeft();
            if (!by)
                by = step;
            EXPECT_EQ(step, *by) << id;
            // Drawn as before, moved (its parent's index is one more: a box was added).
            NodeBox back = after.at(id).box;
            back.translate(-*by);
            EXPECT_TRUE(back.drawsAs(was.box)) << id;
            ++moved;
        }
    }
    EXPECT_GT(untouched, 40);
    EXPECT_GT(moved, 60);
    ASSERT_TRUE(by);
    EXPECT_EQ(by->x(), 0);
    EXPECT_GT(by->y(), 0);
}

TEST_F(DiagramEditItemsTest, anUndoGivesEveryKeptItemItsBoxBack) {
    insertInto("0.2.0", 1);
    m_document.undoStack()->undo();
    expectTheWholeLayout();
    const std::map<std::string, Shown> after = shown();
    ASSERT_EQ(after.size(), m_before.size());
    for (const auto &[id, was] : m_before) {
        ASSERT_TRUE(after.count(id)) << id;
        EXPECT_EQ(after.at(id).box, was.box) << id;
        if (!within(id, "0.2.0")) {
            EXPECT_EQ(after.at(id).item, was.item) << id;
        }
    }
}

TEST_F(DiagramEditItemsTest, aDeleteInTheLastParLeavesEveryOtherParAlone) {
    m_document.undoStack()->push(new commands::DeleteNodeCommand(&m_document, "0.5.3.0"));
    expectTheWholeLayout();
    const std::map<std::string, Shown> after = shown();
    for (const auto &[id, was] : m_before) {
        if (within(id, "0.5") || id == "0")
            continue;
        ASSERT_TRUE(after.count(id)) << id;
        EXPECT_EQ(after.at(id).item, was.item) << id;
        EXPECT_EQ(after.at(id).box, was.box) << id;
    }
}

TEST_F(DiagramEditItemsTest, anInsertAtTheRootLaysTheWholeTermOutAgain) {
    insertInto("0", 0); // at the root: the whole term is the changed subtree
    expectTheWholeLayout();
    EXPECT_EQ(m_pane.scene()->boxesDrawn(), m_pane.scene()->diagramLayout().boxes.size());
    m_document.undoStack()->undo();
    expectTheWholeLayout();
}

} // namespace
} // namespace yalta::editor::diagram
