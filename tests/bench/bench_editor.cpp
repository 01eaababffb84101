// The editor's diagram against the editor issue's targets, on a generated plan of 5,000
// actions in nested pars and conds: open and lay out in at most 300 ms, a full repaint
// at fit-to-window in at most 16 ms, and an edit (insert one action) reflected in the
// scene in at most 20 ms (inserting one action, and moving one by drag and drop).

#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/move_node_command.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_style.h"
#include "editor/diagram/layout_engine.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "lang/analysis.h"
#include "plan_generator.h"
#include "qt_bench.h"

#include <QApplication>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QUndoStack>
#include <benchmark/benchmark.h>

using namespace yalta;

namespace {

QString writePlan(const QTemporaryDir &dir, int actions) {
    return bench::writePlanFile(dir, QStringLiteral("nested.yalta"),
                                bench::generateNestedPlan(actions));
}

// Reading the file, parsing, checking, printing the canonical text, laying out and making
// the scene's items: what opening a file in the studio does before the first paint.
void BM_OpenAndLayout(benchmark::State &state) {
    QTemporaryDir dir;
    const QString path = writePlan(dir, static_cast<int>(state.range(0)));
    for (auto _ : state) {
        editor::PlanDocument document;
        editor::DiagramPane pane(&document);
        if (!document.load(path).ok() || document.errorCount() > 0) {
            state.SkipWithError("the generated plan does not load cleanly");
            break;
        }
        benchmark::DoNotOptimize(pane.scene()->nodeItems().size());
    }
}
BENCHMARK(BM_OpenAndLayout)->Arg(5000)->Unit(benchmark::kMillisecond);

// The layout engine alone, on an analysed program.
void BM_LayoutOnly(benchmark::State &state) {
    const lang::Analysis analysis =
        lang::analyze(bench::generateNestedPlan(static_cast<int>(state.range(0))));
    const editor::diagram::DiagramStyle style;
    for (auto _ : state) {
        editor::diagram::LayoutEngine engine(style);
        const editor::diagram::DiagramLayout layout = engine.layoutPlan(analysis.program);
        benchmark::DoNotOptimize(layout.boxes.size());
    }
}
BENCHMARK(BM_LayoutOnly)->Arg(5000)->Unit(benchmark::kMillisecond);

// Making the scene's items from a program: the layout and one item per node and rule.
void BM_SceneBuild(benchmark::State &state) {
    const lang::Analysis analysis =
        lang::analyze(bench::generateNestedPlan(static_cast<int>(state.range(0))));
    editor::diagram::DiagramScene scene;
    for (auto _ : state) {
        scene.showPlan(analysis.program);
        benchmark::DoNotOptimize(scene.nodeItems().size());
    }
}
BENCHMARK(BM_SceneBuild)->Arg(5000)->Unit(benchmark::kMillisecond);

// One frame of a 1280×800 view showing the whole plan.
void BM_RepaintFitToWindow(benchmark::State &state) {
    const lang::Analysis analysis =
        lang::analyze(bench::generateNestedPlan(static_cast<int>(state.range(0))));
    editor::diagram::DiagramScene scene;
    scene.showPlan(analysis.program);
    QImage frame(1280, 800, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state) {
        QPainter painter(&frame);
        painter.setRenderHint(QPainter::Antialiasing);
        scene.render(&painter, QRectF(frame.rect()), scene.sceneRect(), Qt::KeepAspectRatio);
    }
    state.counters["items"] = static_cast<double>(scene.items().size());
}
BENCHMARK(BM_RepaintFitToWindow)->Arg(5000)->Unit(benchmark::kMillisecond);

// Inserting one action into a branch, until the diagram shows it (an undo between
// iterations brings the plan back).
void BM_InsertOneAction(benchmark::State &state) {
    QTemporaryDir dir;
    const QString path = writePlan(dir, static_cast<int>(state.range(0)));
    editor::PlanDocument document;
    editor::DiagramPane pane(&document);
    if (!document.load(path).ok()) {
        state.SkipWithError("cannot load the generated plan");
        return;
    }
    lang::Node act;
    act.kind = lang::NodeKind::Act;
    act.name.text = "a0"; // used twice: a checker error, which an edit may well cause
    for (auto _ : state) {
        document.undoStack()->push(
            new editor::commands::InsertNodesCommand(&document, "0.0.0", 1, {act}));
        state.PauseTiming();
        document.undoStack()->undo();
        state.ResumeTiming();
    }
}
BENCHMARK(BM_InsertOneAction)->Arg(5000)->Unit(benchmark::kMillisecond);

// Moving one action as a drop on an insertion point does (the sync-rule check on a copy
// of the term, the edit, the relayout), until the diagram shows it: into the next branch
// (range 1 = 0), or from the first par to the last one, across the whole plan (1).
void BM_MoveOneAction(benchmark::State &state) {
    QTemporaryDir dir;
    const int actions = static_cast<int>(state.range(0));
    const QString path = writePlan(dir, actions);
    editor::PlanDocument document;
    editor::DiagramPane pane(&document);
    if (!document.load(path).ok()) {
        state.SkipWithError("cannot load the generated plan");
        return;
    }
    const std::string lastPar = "0." + std::to_string(actions / 10 / 5 - 1);
    const editor::commands::InsertionTarget target{
        editor::commands::InsertionTarget::Kind::Instruction,
        state.range(1) ? lastPar + ".0" : std::string("0.0.1"), 0};
    for (auto _ : state) {
        document.undoStack()->push(
            new editor::commands::MoveNodeCommand(&document, "0.0.0.0", target));
        state.PauseTiming();
        if (document.undoStack()->count() != 1)
            state.SkipWithError("the move was refused");
        document.undoStack()->undo();
        state.ResumeTiming();
    }
}
BENCHMARK(BM_MoveOneAction)->Args({5000, 0})->Args({5000, 1})->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv) {
    return bench::runQtBenchmarks(argc, argv);
}
