// PlanDocument after an edit of the main plan's term (issue 15, item 4): it no longer
// reads its printed text again, and yet its text, program, node places and diagnostics
// are exactly those that reading it again (lang::analyze) gives, on generated plans and
// many random edits of every kind.

#include "editor/commands/insert_nodes_command.h"
#include "editor/plan_document.h"
#include "generated_case.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "tests/editor/nested_plan.h"
#include "tests/editor/plan_files.h"
#include "tests/editor/random_edits.h"

#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

std::string where(const lang::SourcePos &pos) {
    return std::to_string(pos.line) + ":" + std::to_string(pos.column);
}

// Every place the reader gives a term node: its own, its name's, its guards'.
void expectSamePlaces(const lang::Node &shown, const lang::Node &read) {
    EXPECT_TRUE(shown.pos.same(read.pos)) << shown.id << " at " << where(shown.pos) << ", read "
                                          << where(read.pos);
    EXPECT_TRUE(shown.name.pos.same(read.name.pos))
        << shown.id << " name at " << where(shown.name.pos) << ", read " << where(read.name.pos);
    ASSERT_EQ(shown.guards.size(), read.guards.size()) << shown.id;
    for (std::size_t i = 0; i < shown.guards.size(); ++i) {
        EXPECT_TRUE(shown.guards[i].pos.same(read.guards[i].pos)) << shown.id << " guard " << i;
        EXPECT_TRUE(shown.guards[i].condition.pos.same(read.guards[i].condition.pos))
            << shown.id << " guard " << i;
    }
    ASSERT_EQ(shown.children.size(), read.children.size()) << shown.id;
    for (std::size_t i = 0; i < shown.children.size(); ++i)
        expectSamePlaces(shown.children[i], read.children[i]);
}

// The document is what reading its text again gives; true when it is. Its text is the
// canonical text of its program unless an edit left one the reader reshapes (a seq in a
// seq): the document shows what the edit printed, as it always has.
bool expectAsReadAgain(const PlanDocument &document, bool canonical = true) {
    const lang::Analysis again = lang::analyze(document.text());
    EXPECT_TRUE(again.syntaxOk);
    if (canonical) {
        EXPECT_EQ(document.text(), lang::print(again.program));
    }
    EXPECT_TRUE(document.program() == again.program);
    if (!again.program.plan || !document.program().plan)
        return false;
    expectSamePlaces(document.program().plan->body, again.program.plan->body);
    EXPECT_EQ(document.diagnostics().size(), again.diagnostics.size());
    for (std::size_t i = 0; i < std::min(document.diagnostics().size(), again.diagnostics.size());
         ++i) {
        const lang::Diagnostic &shown = document.diagnostics()[i], &read = again.diagnostics[i];
        EXPECT_EQ(shown.message, read.message) << i;
        EXPECT_EQ(shown.severity, read.severity) << i;
        EXPECT_TRUE(shown.pos.same(read.pos))
            << shown.message << " at " << where(shown.pos) << ", read " << where(read.pos);
    }
    return !::testing::Test::HasFailure();
}

// Applies `edits` random edits to the loaded document as a command would (a Term change
// at the subtree edited); how many were placed without reading the text again.
int editAndCompare(PlanDocument &document, std::uint64_t seed, int edits) {
    test::RandomEdits random(seed);
    int placed = 0;
    for (int i = 0; i < edits; ++i) {
        lang::Program edited = document.program();
        const std::string changed = random.next(edited);
        if (changed.empty())
            continue;
        lang::assignIds(edited.plan->body);
        document.applyEdit([&](lang::Program &program) { program.plan->body = edited.plan->body; },
                           DocumentChange{DocumentChange::Kind::Term, changed});
        if (!document.lastEditReread())
            ++placed;
        if (!expectAsReadAgain(document)) {
            ADD_FAILURE() << "seed " << seed << ", edit " << i << " at " << changed;
            return placed;
        }
    }
    return placed;
}

TEST(DocumentPlacesTest, onGeneratedPlansEveryTermEditIsPlacedAsTheReaderWould) {
    test::PlanFiles files;
    int placed = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        PlanDocument document;
        ASSERT_TRUE(
            document.load(files.write(QStringLiteral("generated.yalta"), gen::generateCase(seed).plan))
                .ok());
        ASSERT_TRUE(expectAsReadAgain(document)) << seed;
        placed += editAndCompare(document, seed, 15);
    }
    EXPECT_GT(placed, 500);
}

TEST(DocumentPlacesTest, onANestedPlanEveryTermEditIsPlacedAsTheReaderWould) {
    test::PlanFiles files;
    PlanDocument document;
    ASSERT_TRUE(document.load(files.write(QStringLiteral("nested.yalta"), test::nestedPlan(4))).ok());
    EXPECT_GT(editAndCompare(document, 11, 150), 120);
}

// A command's edit and its undo, both placed, the errors they cause and clear reported.
TEST(DocumentPlacesTest, anInsertAndItsUndoArePlacedWithoutReadingTheText) {
    test::PlanFiles files;
    PlanDocument document;
    ASSERT_TRUE(document.load(files.write(QStringLiteral("nested.yalta"), test::nestedPlan(3))).ok());
    ASSERT_EQ(document.errorCount(), 0);
    lang::Node act;
    act.kind = lang::NodeKind::Act;
    act.name.text = "a0"; // a second use of a0: an error
    document.undoStack()->push(new commands::InsertNodesCommand(&document, "0.1.2", 1, {act}));
    EXPECT_FALSE(document.lastEditReread());
    EXPECT_GT(document.errorCount(), 0);
    EXPECT_TRUE(expectAsReadAgain(document));
    document.undoStack()->undo();
    EXPECT_FALSE(document.lastEditReread());
    EXPECT_EQ(document.errorCount(), 0);
    EXPECT_TRUE(expectAsReadAgain(document));
}

// A seq put where the reader would flatten it is read again (and so flattened).
TEST(DocumentPlacesTest, anEditTheReaderWouldReshapeIsReadAgain) {
    test::PlanFiles files;
    PlanDocument document;
    ASSERT_TRUE(document.load(files.write(QStringLiteral("nested.yalta"), test::nestedPlan(2))).ok());
    document.applyEdit(
        [](lang::Program &program) {
            lang::Node &seq = program.plan->body.children[0].children[0];
            seq.children.push_back(lang::Node::seq({seq.children.front()}));
        },
        DocumentChange{DocumentChange::Kind::Term, "0.0.0"});
    EXPECT_TRUE(document.lastEditReread());
    EXPECT_TRUE(expectAsReadAgain(document, false));
    // The next edit is placed from that reading.
    document.applyEdit([](lang::Program &program) { program.plan->body.children[1].name.text = "S0"; },
                       DocumentChange{DocumentChange::Kind::Term, "0.1"});
    EXPECT_FALSE(document.lastEditReread());
    EXPECT_TRUE(expectAsReadAgain(document));
}

} // namespace
} // namespace yalta::editor
