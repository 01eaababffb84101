// Moving a subtree to an insertion point: one command, redo/undo/redo compared on the
// canonical and the saved text, the path ids of the moved nodes, and the moves refused.

#include "editor/commands/insert_at_command.h"
#include "editor/commands/move_node_command.h"
#include "editor/plan_document.h"
#include "lang/printer.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/plan_files.h"

#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor::commands {
namespace {

using Kind = InsertionTarget::Kind;

class MoveNodeCommandTest : public ::testing::Test {
protected:
    void load(const char *name) {
        ASSERT_TRUE(m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/") + name).ok());
    }
    std::string printed(const std::string &id) const {
        const lang::Node *node = m_document.findNode(id);
        return node ? lang::printNode(*node) : "<none>";
    }
    // Pushes the move, then checks redo -> A, undo -> original, redo -> A, and that the
    // saved file holds A.
    void
    expectMove(const std::string &id, const InsertionTarget &target, const std::string &movedId) {
        const std::string original = m_document.text();
        ASSERT_TRUE(MoveNodeCommand::check(m_document.program(), id, target).ok())
            << MoveNodeCommand::check(m_document.program(), id, target).error();
        const std::string moved = lang::printNode(*m_document.findNode(id));
        const int commands = m_document.undoStack()->count();
        auto *command = new MoveNodeCommand(&m_document, id, target);
        m_document.undoStack()->push(command);
        EXPECT_EQ(command->movedId(), movedId);
        EXPECT_EQ(printed(movedId), moved);
        const std::string stateA = m_document.text();
        EXPECT_NE(stateA, original);
        EXPECT_EQ(m_document.undoStack()->count(), commands + 1);
        m_document.undoStack()->undo();
        EXPECT_EQ(m_document.text(), original);
        m_document.undoStack()->redo();
        EXPECT_EQ(m_document.text(), stateA);
        ASSERT_TRUE(m_document.save(m_files.path("moved.yalta")).ok());
        EXPECT_EQ(test::readPlanText(m_files.path("moved.yalta")), stateA);
    }
    void
    expectRefused(const std::string &id, const InsertionTarget &target, const std::string &why) {
        const std::string original = m_document.text();
        const Status status = MoveNodeCommand::check(m_document.program(), id, target);
        ASSERT_FALSE(status.ok());
        EXPECT_NE(status.error().find(why), std::string::npos) << status.error();
        const int commands = m_document.undoStack()->count();
        m_document.undoStack()->push(new MoveNodeCommand(&m_document, id, target));
        EXPECT_EQ(m_document.undoStack()->count(), commands); // obsolete: dropped
        EXPECT_EQ(m_document.text(), original);
    }

    PlanDocument m_document;
    test::PlanFiles m_files;
};

TEST_F(MoveNodeCommandTest, BetweenBranchesOfAParKeepsItsRules) {
    load("synchronisation.yalta");
    // act2 into a new branch of G1's par: (with act2 act4) still joins two of its actions.
    expectMove("0.0.0.1", {Kind::Branch, "0.0", 3}, "0.0.3.0");
    EXPECT_EQ(printed("0.0.0"), "(seq (act ActAtom act1))");
    EXPECT_EQ(printed("0.0.3"), "(seq (act ActAtom act2))");
    EXPECT_NE(
        m_document.text().find("(sync G1 (with act2 act4) (before act1 act5) (before act4 act6))"),
        std::string::npos);
    EXPECT_EQ(m_document.errorCount(), 0);
}

TEST_F(MoveNodeCommandTest, LaterPlacesShiftWhenTheNodeLeavesTheirSeq) {
    load("every_construct.yalta");
    const std::size_t loopLength = m_document.findNode("0.1.0")->children.size();
    // The react at the start of the plan into the loop's body: the tq becomes 0.0.
    expectMove("0.0", {Kind::Instruction, "0.1.0", 0}, "0.0.0.0");
    EXPECT_EQ(printed("0.0.0.0"), "(react porte_fermee)");
    EXPECT_EQ(m_document.findNode("0.0")->kind, lang::NodeKind::Tq);
    EXPECT_EQ(m_document.findNode("0.0.0")->children.size(), loopLength + 1);
    EXPECT_EQ(m_document.findNode("0.0.0.1")->name.text, "G_cycle");
}

TEST_F(MoveNodeCommandTest, AnOnlyInstructionLeavesNothingAndABodyTakesTheNodesPlace) {
    load("every_construct.yalta");
    // recentrage, alone in the cond's first branch, replaces the otherwise branch's nothing.
    expectMove("0.1.0.1.0.0", {Kind::Body, "0.1.0.1.2", 0}, "0.1.0.1.2.0");
    EXPECT_EQ(printed("0.1.0.1.0"), "(seq nothing)");
    EXPECT_EQ(printed("0.1.0.1.2"), "(seq (act ActAtom recentrage))");
}

TEST_F(MoveNodeCommandTest, ANewBranchOfACondGetsTheFirstDeclaredCondition) {
    load("every_construct.yalta");
    expectMove("0.1.0.3", {Kind::Branch, "0.1.0.1", 3}, "0.1.0.1.3.0");
    const lang::Node *cond = m_document.findNode("0.1.0.1");
    ASSERT_EQ(cond->guards.size(), 4u);
    EXPECT_EQ(cond->guards[3].condition.text, m_document.program().conditions.front().name.text);
    EXPECT_EQ(printed("0.1.0.1.3"), "(seq (act ActAtom comptage))");
}

TEST_F(MoveNodeCommandTest, OntoItselfOrIntoItselfIsRefused) {
    load("synchronisation.yalta");
    expectRefused("0.0.0.0", {Kind::Instruction, "0.0.0", 0}, "already there");
    expectRefused("0.0.0.0", {Kind::Instruction, "0.0.0", 1}, "already there");
    expectRefused("0.0", {Kind::Instruction, "0.0.1", 1}, "into itself");
    expectRefused("0.0", {Kind::Branch, "0.0", 1}, "into itself");
    expectRefused("0.0.0", {Kind::Instruction, "0", 1}, "only an instruction");
    expectRefused("0", {Kind::Instruction, "0", 1}, "only an instruction");
    expectRefused("0.0.0.0", {Kind::Instruction, "0.0.7", 0}, "no such place");
}

TEST_F(MoveNodeCommandTest, AMoveThatBreaksASyncRuleIsRefused) {
    load("synchronisation.yalta");
    // act1 after the par: (before act1 act5) would name an action outside G1's par.
    expectRefused("0.0.0.0", {Kind::Instruction, "0", 1}, "(before act1 act5) of G1");
    // act6 alone is named by (before act4 act6).
    expectRefused("0.0.2.1", {Kind::Instruction, "0", 0}, "(before act4 act6) of G1");
    // act2 before act3 keeps its rules in the par, but (with act2 act4) in one sequence
    // can never hold.
    expectRefused("0.0.0.1", {Kind::Instruction, "0.0.1", 0}, "rules of G1 deadlock");
    // The whole par goes with its rules: allowed.
    const std::string par = printed("0.0");
    m_document.undoStack()->push(
        new InsertAtCommand(&m_document, {Kind::Instruction, "0", 1}, {lang::Node{}}));
    expectMove("0.0", {Kind::Instruction, "0", 2}, "0.1");
    EXPECT_EQ(printed("0.1"), par);
}

TEST(InsertAtCommandTest, EachKindOfTargetRedoUndoRedo) {
    PlanDocument document;
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")).ok());
    const std::string original = document.text();
    lang::Node react;
    react.kind = lang::NodeKind::React;
    react.name.text = "porte_fermee";
    const std::vector<std::pair<InsertionTarget, std::string>> cases = {
        {{Kind::Instruction, "0.1.0", 1}, "0.1.0.1"},
        {{Kind::Body, "0.1.0.1.2", 0}, "0.1.0.1.2.0"},
        {{Kind::Branch, "0.1.0.0", 0}, "0.1.0.0.0.0"},
    };
    for (const auto &[target, id] : cases) {
        document.undoStack()->push(new InsertAtCommand(&document, target, {react}));
        const std::string stateA = document.text();
        ASSERT_NE(document.findNode(id), nullptr) << id;
        EXPECT_EQ(lang::printNode(*document.findNode(id)), "(react porte_fermee)");
        document.undoStack()->undo();
        EXPECT_EQ(document.text(), original);
        document.undoStack()->redo();
        EXPECT_EQ(document.text(), stateA);
        document.undoStack()->undo();
    }
    // A place that does not exist: nothing happens, nothing is kept.
    document.undoStack()->push(new InsertAtCommand(&document, {Kind::Body, "0.1.0", 0}, {react}));
    EXPECT_EQ(document.text(), original);
    EXPECT_EQ(document.undoStack()->count(), 0);
}

} // namespace
} // namespace yalta::editor::commands
