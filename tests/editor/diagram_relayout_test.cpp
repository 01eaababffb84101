// LayoutEngine::relayout (issue 15, item 4): after an edit inside one subtree, the layout
// made from the layout before it is exactly the whole layout of the edited term, on
// generated plans (tests/gen) and on many random edits of every kind the commands make:
// insert, delete, move within a scope, rename, replace a node, change a guard or a par's
// sync graph.

#include "editor/diagram/layout_engine.h"
#include "generated_case.h"
#include "lang/analysis.h"
#include "tests/editor/nested_plan.h"
#include "tests/editor/random_edits.h"

#include <gtest/gtest.h>
#include <sstream>

namespace yalta::editor::diagram {
namespace {

// The first difference between two layouts, to read when they differ.
std::string firstDifference(const DiagramLayout &a, const DiagramLayout &b) {
    std::ostringstream out;
    if (a.boxes.size() != b.boxes.size())
        out << "boxes " << a.boxes.size() << " vs " << b.boxes.size() << "; ";
    for (std::size_t i = 0; i < std::min(a.boxes.size(), b.boxes.size()); ++i)
        if (!(a.boxes[i] == b.boxes[i])) {
            out << "box " << i << " (" << a.boxes[i].id << " vs " << b.boxes[i].id << ") rect "
                << a.boxes[i].rect.x() << "," << a.boxes[i].rect.y() << " vs "
                << b.boxes[i].rect.x() << "," << b.boxes[i].rect.y() << "; ";
            break;
        }
    if (!(a.syncs == b.syncs))
        out << "syncs differ (" << a.syncs.size() << " vs " << b.syncs.size() << "); ";
    if (a.bounds != b.bounds)
        out << "bounds differ";
    return out.str();
}

// Edits the program `edits` times, each time comparing the layout made from the previous
// one with the whole layout; how many edits were compared.
int compareOnEdits(lang::Program program, std::uint64_t seed, int edits) {
    const FixedPitchMeasure measure;
    LayoutEngine engine(measure);
    DiagramLayout shown = engine.layoutPlan(program);
    test::RandomEdits random(seed);
    int compared = 0;
    for (int i = 0; i < edits; ++i) {
        const std::string changed = random.next(program);
        if (changed.empty())
            continue;
        lang::assignIds(program.plan->body);
        const DiagramLayout whole = engine.layoutPlan(program);
        DiagramLayout edited = engine.relayout(std::move(shown), program.plan->body, program,
                                               nullptr, changed);
        EXPECT_TRUE(edited == whole) << "seed " << seed << ", edit " << i << " at " << changed
                                     << ": " << firstDifference(edited, whole);
        if (!(edited == whole))
            return compared;
        ++compared;
        shown = std::move(edited);
    }
    return compared;
}

TEST(DiagramRelayoutTest, onGeneratedPlansEveryEditGivesTheWholeLayout) {
    int compared = 0;
    for (std::uint64_t seed = 1; seed <= 80; ++seed) {
        lang::Analysis analysis = lang::analyze(gen::generateCase(seed).plan);
        ASSERT_TRUE(analysis.syntaxOk) << seed;
        ASSERT_TRUE(analysis.program.plan) << seed;
        compared += compareOnEdits(std::move(analysis.program), seed, 25);
    }
    EXPECT_GT(compared, 1000);
}

TEST(DiagramRelayoutTest, onANestedPlanWithSyncGraphsEveryEditGivesTheWholeLayout) {
    lang::Analysis analysis = lang::analyze(test::nestedPlan(6));
    ASSERT_TRUE(analysis.syntaxOk);
    ASSERT_FALSE(lang::hasErrors(analysis.diagnostics));
    EXPECT_GT(compareOnEdits(std::move(analysis.program), 7, 300), 250);
}

TEST(DiagramRelayoutTest, aLayoutOfAnotherTermIsNotUsed) {
    const lang::Program small = lang::analyze(test::nestedPlan(1)).program;
    lang::Program large = lang::analyze(test::nestedPlan(3)).program;
    const FixedPitchMeasure measure;
    LayoutEngine engine(measure);
    const DiagramLayout whole = engine.layoutPlan(large);
    // An id the earlier layout has not got, and one that names no node at all.
    EXPECT_EQ(engine.relayout(engine.layoutPlan(small), large.plan->body, large, nullptr, "0.2"),
              whole);
    EXPECT_EQ(engine.relayout(engine.layoutPlan(large), large.plan->body, large, nullptr, "0.9.9"),
              whole);
    EXPECT_EQ(engine.relayout(DiagramLayout(), large.plan->body, large, nullptr, "0.1"), whole);
}

} // namespace
} // namespace yalta::editor::diagram
