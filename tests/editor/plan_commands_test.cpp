// Every edit command: redo gives state A, undo the original, redo A again, compared on
// the canonical text; and a plan built through the commands alone.

#include "editor/commands/add_branch_command.h"
#include "editor/commands/add_instance_command.h"
#include "editor/commands/add_sync_rule_command.h"
#include "editor/commands/delete_node_command.h"
#include "editor/commands/insert_at_command.h"
#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/move_branch_command.h"
#include "editor/commands/move_node_command.h"
#include "editor/commands/remove_branch_command.h"
#include "editor/commands/remove_sync_rule_command.h"
#include "editor/commands/set_actual_command.h"
#include "editor/commands/set_guard_command.h"
#include "editor/commands/set_instance_class_command.h"
#include "editor/commands/set_node_name_command.h"
#include "editor/commands/set_plan_header_command.h"
#include "editor/plan_document.h"
#include "lang/printer.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/plan_files.h"

#include <QSignalSpy>
#include <QUndoStack>
#include <gtest/gtest.h>
#include <sstream>

namespace yalta::editor::commands {
namespace {

lang::Node act(const std::string &name, lang::ActType type = lang::ActType::Atom) {
    lang::Node node;
    node.kind = lang::NodeKind::Act;
    node.actType = type;
    node.name.text = name;
    return node;
}

lang::Node nothing() {
    return lang::Node{};
}

lang::SyncRule rule(lang::SyncKind kind, const std::string &first, const std::string &second) {
    return lang::SyncRule{kind, lang::Name{first, {}}, lang::Name{second, {}}, {}};
}

using test::withoutCommentLines;

// The canonical text without its comment lines.
std::string withoutComments(const std::string &text) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line))
        if (line.empty() || line.front() != ';')
            out += line + '\n';
    return out;
}

class PlanCommandsTest : public ::testing::Test {
protected:
    void open(const QString &example) {
        ASSERT_TRUE(m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/") + example).ok());
        ASSERT_TRUE(m_document.syntaxOk());
    }
    void openText(const std::string &text) {
        ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("plan.yalta"), text)).ok());
        ASSERT_TRUE(m_document.syntaxOk());
    }

    // Pushes the command and checks redo -> A, undo -> original, redo -> A; returns A.
    std::string redoUndoRedo(QUndoCommand *command) {
        QUndoStack &stack = *m_document.undoStack();
        const std::string original = m_document.text();
        QSignalSpy edited(&m_document, &PlanDocument::edited);
        stack.push(command);
        EXPECT_EQ(stack.count(), 1) << "the command did not apply";
        EXPECT_EQ(edited.count(), 1);
        const std::string a = m_document.text();
        EXPECT_NE(a, original);
        EXPECT_TRUE(m_document.isModified());
        EXPECT_TRUE(m_document.syntaxOk()) << a;
        EXPECT_EQ(a, lang::print(m_document.program()));

        stack.undo();
        EXPECT_EQ(m_document.text(), original);
        EXPECT_FALSE(m_document.isModified());
        stack.redo();
        EXPECT_EQ(m_document.text(), a);
        return a;
    }

    bool hasError(const std::string &needle) const {
        for (const lang::Diagnostic &d : m_document.diagnostics())
            if (d.severity == lang::Severity::Error && d.message.find(needle) != std::string::npos)
                return true;
        return false;
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
};

TEST_F(PlanCommandsTest, InsertNodesAtAnInsertionPoint) {
    open(QStringLiteral("synchronisation.yalta"));
    openText(m_document.text() + "(action act7 step)\n");
    const std::string a =
        redoUndoRedo(new InsertNodesCommand(&m_document, "0.0.1", 1, {act("act7")}));
    EXPECT_NE(a.find("(seq (act ActAtom act3) (act ActAtom act7) (act ActAtom act4))"),
              std::string::npos)
        << a;
    ASSERT_NE(m_document.findNode("0.0.1.1"), nullptr);
    EXPECT_EQ(m_document.findNode("0.0.1.1")->name.text, "act7");
    EXPECT_EQ(m_document.errorCount(), 0);
}

TEST_F(PlanCommandsTest, InsertingASeqInsertsItsInstructions) {
    open(QStringLiteral("synchronisation.yalta"));
    lang::Node seq = lang::Node::seq({nothing(), nothing()});
    redoUndoRedo(new InsertNodesCommand(&m_document, "0", 1, {seq}));
    ASSERT_EQ(m_document.program().plan->body.children.size(), 3u);
    EXPECT_EQ(m_document.findNode("0.2")->kind, lang::NodeKind::Nothing);
}

TEST_F(PlanCommandsTest, ACommandOnAMissingNodeChangesNothing) {
    open(QStringLiteral("synchronisation.yalta"));
    const std::string original = m_document.text();
    QUndoStack &stack = *m_document.undoStack();
    stack.push(new InsertNodesCommand(&m_document, "0.7", 0, {nothing()}));
    stack.push(new InsertNodesCommand(&m_document, "0.0", 0, {nothing()})); // a par, no seq
    stack.push(new DeleteNodeCommand(&m_document, "0.0.0.9"));
    stack.push(new RemoveBranchCommand(&m_document, "0.0.0", 0));
    stack.push(new SetNodeNameCommand(&m_document, "0.0.0", "x")); // a seq has no name
    stack.push(new SetActualCommand(&m_document, "act1", "who", "(+ 1"));
    EXPECT_EQ(stack.count(), 0);
    EXPECT_EQ(m_document.text(), original);
    EXPECT_FALSE(m_document.isModified());
}

TEST_F(PlanCommandsTest, DeleteASubtree) {
    open(QStringLiteral("every_construct.yalta"));
    // The tq (0.1) and everything in it.
    const std::string a = redoUndoRedo(new DeleteNodeCommand(&m_document, "0.1"));
    EXPECT_EQ(a.find("(tq"), std::string::npos);
    EXPECT_EQ(m_document.program().plan->body.children.size(), 2u);
    EXPECT_EQ(m_document.findNode("0.1")->kind, lang::NodeKind::Alt); // ids follow the term
}

TEST_F(PlanCommandsTest, DeletingTheLastInstructionLeavesNothing) {
    open(QStringLiteral("synchronisation.yalta"));
    redoUndoRedo(new DeleteNodeCommand(&m_document, "0.0.2.1"));
    QUndoStack &stack = *m_document.undoStack();
    stack.clear();
    const std::string a = redoUndoRedo(new DeleteNodeCommand(&m_document, "0.0.2.0"));
    EXPECT_NE(a.find("(seq nothing)"), std::string::npos) << a;
    EXPECT_TRUE(m_document.syntaxOk());
}

TEST_F(PlanCommandsTest, AddAndRemoveABranchOfAPar) {
    open(QStringLiteral("synchronisation.yalta"));
    std::string a = redoUndoRedo(new AddBranchCommand(&m_document, "0.0", 3, nothing()));
    EXPECT_EQ(m_document.findNode("0.0")->children.size(), 4u);
    EXPECT_NE(a.find("(seq nothing)"), std::string::npos);

    m_document.undoStack()->clear();
    a = redoUndoRedo(new RemoveBranchCommand(&m_document, "0.0", 1));
    EXPECT_EQ(a.find("(act ActAtom act3)"), std::string::npos);
    EXPECT_EQ(m_document.findNode("0.0")->children.size(), 3u);
}

TEST_F(PlanCommandsTest, CondBranchesComeAndGoWithTheirGuard) {
    open(QStringLiteral("every_construct.yalta"));
    const std::string cond = "0.1.0.1"; // in the tq's body: the par, then the cond
    ASSERT_EQ(m_document.findNode(cond)->kind, lang::NodeKind::Cond);
    lang::Guard guard;
    guard.condition.text = "piece_lourde";
    std::string a = redoUndoRedo(new AddBranchCommand(&m_document, cond, 0, nothing(), guard));
    EXPECT_EQ(m_document.findNode(cond)->guards.size(), 4u);
    EXPECT_EQ(m_document.findNode(cond)->guards[0].condition.text, "piece_lourde");

    m_document.undoStack()->clear();
    a = redoUndoRedo(new RemoveBranchCommand(&m_document, cond, 0));
    EXPECT_EQ(m_document.findNode(cond)->guards[0].condition.text, "piece_decentree");

    m_document.undoStack()->clear();
    // A cond branch needs a guard, a par branch has none.
    m_document.undoStack()->push(new AddBranchCommand(&m_document, cond, 0, nothing()));
    EXPECT_EQ(m_document.undoStack()->count(), 0);
}

TEST_F(PlanCommandsTest, ReorderBranches) {
    open(QStringLiteral("every_construct.yalta"));
    const std::string cond = "0.1.0.1";
    redoUndoRedo(new MoveBranchCommand(&m_document, cond, 0, 1));
    const lang::Node *moved = m_document.findNode(cond);
    EXPECT_EQ(moved->guards[0].condition.text, "piece_lourde");
    EXPECT_EQ(moved->guards[1].condition.text, "piece_decentree");
    EXPECT_EQ(moved->children[1].children[0].name.text, "recentrage");
}

TEST_F(PlanCommandsTest, SetTheNamesNodesCarry) {
    open(QStringLiteral("every_construct.yalta"));
    std::string a = redoUndoRedo(new SetNodeNameCommand(&m_document, "0.0", "reprise"));
    EXPECT_NE(a.find("(react reprise)\n    (tq"), std::string::npos) << a;

    m_document.undoStack()->clear();
    a = redoUndoRedo(new SetNodeNameCommand(&m_document, "0.2", "2")); // the alt's number
    EXPECT_NE(a.find("(alt 2 "), std::string::npos);

    m_document.undoStack()->clear();
    // mise_en_stock, the composite in the loop's body, becomes rangement.
    a = redoUndoRedo(new SetNodeNameCommand(&m_document, "0.1.0.2", "rangement"));
    EXPECT_EQ(a.find("(act ActComp mise_en_stock)"), std::string::npos);
    EXPECT_EQ(m_document.findNode("0.1.0.2")->name.text, "rangement");
    EXPECT_TRUE(hasError("rangement")); // now used twice: the checker says so
}

TEST_F(PlanCommandsTest, SetConditions) {
    open(QStringLiteral("every_construct.yalta"));
    std::string a = redoUndoRedo(new SetGuardCommand(&m_document, "0.1.0.1", 2, "piece_lourde"));
    EXPECT_EQ(m_document.findNode("0.1.0.1")->guards[2].condition.text, "piece_lourde");
    m_document.undoStack()->clear();
    a = redoUndoRedo(new SetGuardCommand(&m_document, "0.1", 0, "piece_decentree"));
    EXPECT_NE(a.find("(tq\n      (condition piece_decentree)"), std::string::npos) << a;
}

TEST_F(PlanCommandsTest, SetAnInstanceClassAndItsParameters) {
    open(QStringLiteral("every_construct.yalta"));
    std::string a = redoUndoRedo(new SetInstanceClassCommand(&m_document, "b2_recul", "lacher"));
    EXPECT_NE(a.find("(action b2_recul lacher"), std::string::npos);

    m_document.undoStack()->clear();
    a = redoUndoRedo(new SetActualCommand(&m_document, "b1_approche", "ou", "(vec 0.1 0.2 0.3)"));
    EXPECT_NE(a.find("(action b1_approche aller (effecteur bras1) (ou (vec 0.1 0.2 0.3))"),
              std::string::npos)
        << a;

    m_document.undoStack()->clear();
    a = redoUndoRedo(new SetActualCommand(&m_document, "comptage", "extra", "*cycle.count"));
    EXPECT_NE(a.find("(action comptage compter (extra *cycle.count))"), std::string::npos) << a;
}

TEST_F(PlanCommandsTest, AddAndRemoveSyncRules) {
    open(QStringLiteral("synchronisation.yalta"));
    std::string a = redoUndoRedo(
        new AddSyncRuleCommand(&m_document, "G1", 3, rule(lang::SyncKind::Before, "act3", "act6")));
    EXPECT_NE(a.find("(before act4 act6) (before act3 act6))"), std::string::npos) << a;

    m_document.undoStack()->clear();
    a = redoUndoRedo(new RemoveSyncRuleCommand(&m_document, "G1", 0));
    EXPECT_NE(a.find("(sync G1 (before act1 act5)"), std::string::npos) << a;

    m_document.undoStack()->clear();
    a = redoUndoRedo(
        new AddSyncRuleCommand(&m_document, "G2", 0, rule(lang::SyncKind::With, "act1", "act3")));
    EXPECT_NE(a.find("(sync G2 (with act1 act3))"), std::string::npos) << a;
}

TEST_F(PlanCommandsTest, SetThePlansNameAndParameters) {
    open(QStringLiteral("synchronisation.yalta"));
    lang::Binding speed{lang::Name{"vitesse", {}}, lang::Expr{}};
    speed.value.number = 0.25;
    std::vector<lang::Binding> params = m_document.program().plan->params;
    params.push_back(speed);
    const std::string a = redoUndoRedo(new SetPlanHeaderCommand(&m_document, "sync2", params));
    EXPECT_NE(a.find("(plan sync2\n  (params (vitesse 0.25))"), std::string::npos) << a;
    // Two parameters of one name, a name that is none, or no change: nothing is pushed.
    m_document.undoStack()->clear();
    params.push_back(speed);
    m_document.undoStack()->push(new SetPlanHeaderCommand(&m_document, "sync2", params));
    m_document.undoStack()->push(new SetPlanHeaderCommand(&m_document, "2x", {}));
    m_document.undoStack()->push(
        new SetPlanHeaderCommand(&m_document, "sync2", m_document.program().plan->params));
    EXPECT_EQ(m_document.undoStack()->count(), 0);
    EXPECT_EQ(SetPlanHeaderCommand::check("sync2", params).error(),
              "the plan has a parameter 'vitesse' already");
}

TEST_F(PlanCommandsTest, AddAnInstance) {
    open(QStringLiteral("synchronisation.yalta"));
    lang::ActionDecl action;
    action.name.text = "act7";
    action.className.text = "step";
    const std::string a = redoUndoRedo(new AddInstanceCommand(&m_document, action));
    EXPECT_NE(a.find("(action act6 step)\n\n(action act7 step)"), std::string::npos);
    // A second instance of that name is refused.
    m_document.undoStack()->push(new AddInstanceCommand(&m_document, action));
    EXPECT_EQ(m_document.undoStack()->count(), 1);
}

// A composite class's body and its local declarations (language.md §2), edited by the
// same commands given the class as scope and "CLASS:PATH" ids.
const std::string kCompositePlan = "(class pas (kind atomic) (params x) (duration 1 2))\n"
                                   "(class autre (kind atomic) (params x) (duration 1 2))\n"
                                   "(class double (kind composite)\n"
                                   "  (action un pas (x 1))\n"
                                   "  (action deux pas (x 2))\n"
                                   "  (sync G1 (before un deux))\n"
                                   "  (body (seq (par G1 (seq (act ActAtom un)) "
                                   "(seq (act ActAtom deux))))))\n"
                                   "(action d double)\n"
                                   "(plan p (seq (act ActComp d)))\n";

TEST_F(PlanCommandsTest, InstanceAndSyncCommandsActInAClassScope) {
    openText(kCompositePlan);
    ASSERT_EQ(m_document.errorCount(), 0);
    lang::ActionDecl trois;
    trois.name.text = "trois";
    trois.className.text = "pas";
    trois.actuals.push_back(lang::Binding{lang::Name{"x", {}}, lang::Expr{}});
    trois.actuals.front().value.kind = lang::ExprKind::Number;
    trois.actuals.front().value.number = 3;
    std::string a = redoUndoRedo(new AddInstanceCommand(&m_document, trois, "double"));
    EXPECT_NE(a.find("(action deux pas (x 2))\n  (action trois pas (x 3))"), std::string::npos)
        << a;
    EXPECT_EQ(m_document.program().findAction("trois"), nullptr); // not the plan's

    m_document.undoStack()->clear();
    a = redoUndoRedo(new SetInstanceClassCommand(&m_document, "un", "autre", "double"));
    EXPECT_NE(a.find("(action un autre (x 1))"), std::string::npos) << a;

    m_document.undoStack()->clear();
    a = redoUndoRedo(new SetActualCommand(&m_document, "deux", "x", "(+ 2 1)", "double"));
    EXPECT_NE(a.find("(action deux pas (x (+ 2 1)))"), std::string::npos) << a;

    m_document.undoStack()->clear();
    a = redoUndoRedo(new AddSyncRuleCommand(&m_document, "G1", 1,
                                            rule(lang::SyncKind::With, "deux", "un"), "double"));
    EXPECT_NE(a.find("(sync G1 (before un deux) (with deux un))"), std::string::npos) << a;
    EXPECT_TRUE(m_document.program().syncs.empty());

    m_document.undoStack()->clear();
    a = redoUndoRedo(new RemoveSyncRuleCommand(&m_document, "G1", 0, "double"));
    EXPECT_NE(a.find("  (sync G1 (with deux un))"), std::string::npos) << a;

    // The plan's scope has no such instance or graph: nothing is pushed.
    m_document.undoStack()->clear();
    m_document.undoStack()->push(new SetInstanceClassCommand(&m_document, "un", "autre"));
    m_document.undoStack()->push(new RemoveSyncRuleCommand(&m_document, "G1", 0));
    m_document.undoStack()->push(new AddInstanceCommand(&m_document, trois, "pas")); // atomic
    EXPECT_EQ(m_document.undoStack()->count(), 0);
}

TEST_F(PlanCommandsTest, TermCommandsReadABodysNodesByTheirClassScopedIds) {
    openText(kCompositePlan);
    std::vector<lang::Node> inserted;
    inserted.push_back(nothing());
    std::string a = redoUndoRedo(new InsertAtCommand(
        &m_document, {InsertionTarget::Kind::Branch, "double:0.0", 2}, std::move(inserted)));
    EXPECT_NE(a.find("(seq (act ActAtom deux)) (seq nothing))"), std::string::npos) << a;

    m_document.undoStack()->clear();
    // deux goes after un in the first branch: the rule still joins two actions of the par;
    // the branch it leaves keeps nothing.
    a = redoUndoRedo(new MoveNodeCommand(&m_document, "double:0.0.1.0",
                                         {InsertionTarget::Kind::Instruction, "double:0.0.0", 1}));
    EXPECT_NE(a.find("(par G1 (seq (act ActAtom un) (act ActAtom deux)) (seq nothing) (seq "
                     "nothing))"),
              std::string::npos)
        << a;
    // Out of the body into the plan: refused, with the reason.
    const Status across = MoveNodeCommand::check(m_document.program(), "double:0.0.0.0",
                                                 {InsertionTarget::Kind::Instruction, "0", 1});
    ASSERT_FALSE(across.ok());
    EXPECT_EQ(across.error(), "a node moves within its own plan or class body");
}

// Report §4.2 from a document that holds only its class and an empty plan, through the
// commands the palette and menus use; the result is plans/synchronisation.yalta.
// The plan with every construct (plans/every_construct.yalta) from its declarations and an
// empty body, through the insertions the palette makes (a construct with placeholders,
// an act), the branch commands and the names: the result is the file's text, its
// comments aside.
TEST_F(PlanCommandsTest, BuildThePlanWithEveryConstructThroughCommands) {
    const std::string file = withoutCommentLines(
        test::readPlanText(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")));
    const std::size_t body = file.find("  (seq\n    (react porte_fermee)");
    ASSERT_NE(body, std::string::npos);
    openText(file.substr(0, body) + "  (seq nothing))\n");
    const std::string start = m_document.text();
    const auto node = [](lang::NodeKind kind, const std::string &name, int branches) {
        lang::Node n;
        n.kind = kind;
        n.name.text = name;
        if (kind == lang::NodeKind::Par || kind == lang::NodeKind::Alt)
            n.state = lang::State::Begin;
        for (int i = 0; i < branches; ++i)
            n.children.push_back(lang::Node::seq({nothing()}));
        return n;
    };
    const auto guarded = [&node](lang::NodeKind kind, std::vector<std::string> conditions) {
        lang::Node n = node(kind, {}, static_cast<int>(conditions.size()));
        for (const std::string &condition : conditions) {
            lang::Guard guard;
            guard.condition.text = condition;
            n.guards.push_back(guard);
        }
        return n;
    };
    QUndoStack &stack = *m_document.undoStack();
    const auto insert = [this, &stack](InsertionTarget::Kind kind, const std::string &container,
                                       std::size_t index, std::vector<lang::Node> nodes) {
        stack.push(new InsertAtCommand(&m_document, {kind, container, index}, std::move(nodes)));
    };
    using K = InsertionTarget::Kind;
    using N = lang::NodeKind;
    insert(K::Body, "0", 0, {node(N::React, "porte_fermee", 0)});
    insert(K::Instruction, "0", 1, {guarded(N::Tq, {"encore"})});
    insert(K::Instruction, "0", 2, {node(N::Alt, "fin_de_poste", 2)});
    // The loop's body: the cycle's par, the cond, the stock and the count.
    insert(K::Body, "0.1.0", 0, {node(N::Par, "G_cycle", 2)});
    insert(K::Body, "0.1.0.0.0", 0, {act("b1_approche"), act("b1_prise"), act("b1_transport")});
    insert(K::Body, "0.1.0.0.1", 0, {act("b2_attente"), node(N::Par, "none", 2), act("b2_recul")});
    insert(K::Body, "0.1.0.0.1.1.0", 0, {act("b2_suivi", lang::ActType::Cont)});
    insert(K::Body, "0.1.0.0.1.1.1", 0, {act("mesure")});
    insert(K::Instruction, "0.1.0", 1, {guarded(N::Cond, {"piece_decentree", "T"})});
    lang::Guard heavy;
    heavy.condition.text = "piece_lourde";
    stack.push(
        new AddBranchCommand(&m_document, "0.1.0.1", 1, lang::Node::seq({nothing()}), heavy));
    insert(K::Body, "0.1.0.1.0", 0, {act("recentrage")});
    insert(K::Body, "0.1.0.1.1", 0, {node(N::Alt, "1", 2)});
    insert(K::Body, "0.1.0.1.1.0.0", 0, {act("inspection")});
    insert(K::Instruction, "0.1.0", 2,
           {act("mise_en_stock", lang::ActType::Comp), act("comptage")});
    // The end of shift.
    insert(K::Body, "0.2.0", 0, {act("rangement", lang::ActType::Comp)});
    insert(K::Body, "0.2.1", 0, {node(N::React, "reprise", 0), act("pause_fin")});
    EXPECT_EQ(stack.count(), 16);

    const std::string expected = lang::print(lang::analyze(file).program);
    EXPECT_EQ(m_document.text(), expected);
    EXPECT_EQ(m_document.errorCount(), 0);
    while (stack.canUndo())
        stack.undo();
    EXPECT_EQ(m_document.text(), start);
    while (stack.canRedo())
        stack.redo();
    EXPECT_EQ(m_document.text(), expected);
}

TEST_F(PlanCommandsTest, BuildTheSynchronisationPlanThroughCommands) {
    openText("(yalta 1)\n(class step (kind atomic) (duration 1 3))\n"
             "(plan synchronisation (params) (seq nothing))\n");
    QUndoStack &stack = *m_document.undoStack();
    for (int i = 1; i <= 6; ++i) {
        lang::ActionDecl action;
        action.name.text = "act" + std::to_string(i);
        action.className.text = "step";
        stack.push(new AddInstanceCommand(&m_document, action));
    }
    lang::Node par;
    par.kind = lang::NodeKind::Par;
    par.state = lang::State::Begin;
    par.name.text = "none";
    par.children.push_back(lang::Node::seq({nothing()}));
    stack.push(new InsertNodesCommand(&m_document, "0", 0, {par}));
    stack.push(new DeleteNodeCommand(&m_document, "0.1")); // the nothing after it
    stack.push(new InsertNodesCommand(&m_document, "0.0.0", 0, {act("act1"), act("act2")}));
    stack.push(new DeleteNodeCommand(&m_document, "0.0.0.2"));
    stack.push(
        new AddBranchCommand(&m_document, "0.0", 1, lang::Node::seq({act("act3"), act("act4")})));
    stack.push(
        new AddBranchCommand(&m_document, "0.0", 2, lang::Node::seq({act("act5"), act("act6")})));
    stack.push(new SetNodeNameCommand(&m_document, "0.0", "G1"));
    stack.push(
        new AddSyncRuleCommand(&m_document, "G1", 0, rule(lang::SyncKind::With, "act2", "act4")));
    stack.push(
        new AddSyncRuleCommand(&m_document, "G1", 1, rule(lang::SyncKind::Before, "act1", "act5")));
    stack.push(
        new AddSyncRuleCommand(&m_document, "G1", 2, rule(lang::SyncKind::Before, "act4", "act6")));
    EXPECT_EQ(stack.count(), 16);

    const std::string expected = withoutComments(lang::print(
        test::loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta"))));
    EXPECT_EQ(m_document.text(), expected);
    EXPECT_TRUE(m_document.diagnostics().empty());
    // Saved and opened again, it is the same text.
    const QString saved = m_files.path(QStringLiteral("built.yalta"));
    ASSERT_TRUE(m_document.save(saved).ok());
    PlanDocument reopened;
    ASSERT_TRUE(reopened.load(saved).ok());
    EXPECT_EQ(reopened.text(), expected);

    // And back to the start, one edit at a time.
    while (stack.canUndo())
        stack.undo();
    EXPECT_NE(m_document.text().find("(seq nothing)"), std::string::npos);
    EXPECT_TRUE(m_document.isModified()); // the saved state is the built plan
}

} // namespace
} // namespace yalta::editor::commands
