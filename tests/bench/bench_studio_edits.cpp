// Issue 15's editing targets, in the real main window (offscreen unless told otherwise):
// on a generated plan of 5,000 and of 50,000 actions, the time from one edit command
// (insert, move, delete one action, and the undo of an insert) to the next idle turn of
// the event loop, every view connected to the document having caught up; and the time
// to open the 50,000-action file until the window is idle; and in Run mode, the time from
// one reaction's status notifications to the next idle turn.

#include "app/studio/main_window.h"
#include "editor/commands/delete_node_command.h"
#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/move_node_command.h"
#include "editor/plan_document.h"
#include "monitor/run_mode.h"
#include "monitor/run_session.h"
#include "plan_generator.h"
#include "qt_bench.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <map>
#include <memory>
#include <utility>
#include <vector>

using namespace yalta;

namespace {

QString writePlan(const QTemporaryDir &dir, int actions) {
    return bench::writePlanFile(dir, QStringLiteral("nested%1.yalta").arg(actions),
                                bench::generateNestedPlan(actions));
}

// Lets every posted event and due zero-time timer run: the next idle turn.
void untilIdle() {
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents(QEventLoop::AllEvents);
    QCoreApplication::sendPostedEvents();
}

// A main window on the plan file, in Run mode when asked, shown and idle; none when the
// file cannot be opened or run.
std::unique_ptr<studio::MainWindow> shownWindow(const QString &path, bool run) {
    auto window = std::make_unique<studio::MainWindow>();
    if (path.isEmpty() || !window->openFile(path).ok() || (run && !window->startRun().ok()))
        return nullptr;
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        return nullptr;
    untilIdle();
    return window;
}

// One shown main window per plan size, opened once for all the edit benchmarks.
struct OpenPlan {
    QTemporaryDir dir;
    std::unique_ptr<studio::MainWindow> window;
};

// They go before the QApplication (main clears them).
std::map<int, std::unique_ptr<OpenPlan>> &openPlans() {
    static std::map<int, std::unique_ptr<OpenPlan>> open;
    return open;
}

studio::MainWindow *windowOn(int actions) {
    std::unique_ptr<OpenPlan> &plan = openPlans()[actions];
    if (!plan) {
        plan = std::make_unique<OpenPlan>();
        plan->window = shownWindow(writePlan(plan->dir, actions), false);
    }
    return plan->window.get();
}

// The document of the window on the benchmark's plan size, or null (the run skipped).
editor::PlanDocument *documentFor(benchmark::State &state) {
    studio::MainWindow *window = windowOn(static_cast<int>(state.range(0)));
    if (!window) {
        state.SkipWithError("cannot open the generated plan");
        return nullptr;
    }
    return window->document();
}

lang::Node oneAction() {
    lang::Node act;
    act.kind = lang::NodeKind::Act;
    act.name.text = "a0"; // used twice: a checker error, which an edit may well cause
    return act;
}

// Times `edit` pushed on the window's undo stack until idle, undoing it untimed after.
template<class MakeCommand>
void timeEdit(benchmark::State &state, MakeCommand makeCommand) {
    editor::PlanDocument *document = documentFor(state);
    if (!document)
        return;
    int reread = 0;
    for (auto _ : state) {
        document->undoStack()->push(makeCommand(document));
        untilIdle();
        state.PauseTiming();
        reread += document->lastEditReread() ? 1 : 0;
        if (document->undoStack()->index() != 1)
            state.SkipWithError("the edit was refused");
        document->undoStack()->undo();
        untilIdle();
        document->undoStack()->clear();
        state.ResumeTiming();
    }
    // The timed edits whose text the document read again (0: each was placed by the
    // printer, PlanDocument::placeTermEdit).
    state.counters["reread"] = reread;
}

void BM_StudioInsertOneAction(benchmark::State &state) {
    timeEdit(state, [](editor::PlanDocument *document) {
        return new editor::commands::InsertNodesCommand(document, "0.0.0", 1, {oneAction()});
    });
}
BENCHMARK(BM_StudioInsertOneAction)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);

void BM_StudioMoveOneAction(benchmark::State &state) {
    const editor::commands::InsertionTarget target{
        editor::commands::InsertionTarget::Kind::Instruction, std::string("0.0.1"), 0};
    timeEdit(state, [&](editor::PlanDocument *document) {
        return new editor::commands::MoveNodeCommand(document, "0.0.0.0", target);
    });
}
BENCHMARK(BM_StudioMoveOneAction)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);

void BM_StudioDeleteOneAction(benchmark::State &state) {
    timeEdit(state, [](editor::PlanDocument *document) {
        return new editor::commands::DeleteNodeCommand(document, "0.0.0.0");
    });
}
BENCHMARK(BM_StudioDeleteOneAction)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);

// The undo of an insert, timed; the insert itself untimed.
void BM_StudioUndoInsert(benchmark::State &state) {
    editor::PlanDocument *document = documentFor(state);
    if (!document)
        return;
    int reread = 0;
    for (auto _ : state) {
        state.PauseTiming();
        document->undoStack()->push(
            new editor::commands::InsertNodesCommand(document, "0.0.0", 1, {oneAction()}));
        untilIdle();
        state.ResumeTiming();
        document->undoStack()->undo();
        untilIdle();
        state.PauseTiming();
        reread += document->lastEditReread() ? 1 : 0;
        document->undoStack()->clear();
        state.ResumeTiming();
    }
    state.counters["reread"] = reread;
}
BENCHMARK(BM_StudioUndoInsert)->Arg(5000)->Arg(50000)->Unit(benchmark::kMillisecond);

// Opening the file in a fresh window, until the window is idle.
void BM_StudioOpen(benchmark::State &state) {
    QTemporaryDir dir;
    const QString path = writePlan(dir, static_cast<int>(state.range(0)));
    for (auto _ : state) {
        studio::MainWindow window;
        window.show();
        untilIdle();
        QElapsedTimer opening;
        opening.start();
        if (!window.openFile(path).ok())
            state.SkipWithError("cannot open the generated plan");
        untilIdle();
        state.SetIterationTime(opening.nsecsElapsed() / 1e9);
    }
}
BENCHMARK(BM_StudioOpen)
    ->Arg(5000)
    ->Arg(50000)
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

using Changes = std::vector<std::pair<QString, exec::NodeStatus>>;

void collectIds(const lang::Node &node, std::vector<std::string> &ids) {
    ids.push_back(node.id);
    for (const lang::Node &child : node.children)
        collectIds(child, ids);
}

// The 50,000-action plan in Run mode, and one reaction of it recorded: the status changes
// the interpreter announced (none of the root's: a reaction deep in the plan, as most
// are), and each node's status before it, to put back between iterations.
struct RunningPlan {
    QTemporaryDir dir;
    std::unique_ptr<studio::MainWindow> window;
    Changes reaction;
    Changes before;
};

// They go before the QApplication (main clears them).
std::map<int, std::unique_ptr<RunningPlan>> &runningPlans() {
    static std::map<int, std::unique_ptr<RunningPlan>> running;
    return running;
}

RunningPlan *runningPlan(int actions) {
    std::unique_ptr<RunningPlan> &plan = runningPlans()[actions];
    if (plan)
        return plan->window ? plan.get() : nullptr;
    plan = std::make_unique<RunningPlan>();
    plan->window = shownWindow(writePlan(plan->dir, actions), true);
    if (!plan->window)
        return nullptr;
    monitor::RunSession *session = plan->window->runMode()->session();
    std::vector<std::string> ids;
    collectIds(session->program().plan->body, ids);
    Changes changes;
    const QMetaObject::Connection recording =
        QObject::connect(session, &monitor::RunSession::nodeStatusChanged,
                         [&changes](const QString &id, exec::NodeStatus status) {
                             changes.emplace_back(id, status);
                         });
    for (int i = 0; i < 50 && !session->completed() && plan->reaction.empty(); ++i) {
        std::map<std::string, exec::NodeStatus> statuses;
        for (const std::string &id : ids)
            statuses[id] = session->nodeStatus(id);
        changes.clear();
        session->clock().step();
        untilIdle();
        const bool touchesRoot = std::any_of(changes.begin(), changes.end(),
                                             [](const auto &c) { return c.first == "0"; });
        if (changes.empty() || touchesRoot)
            continue;
        plan->reaction = changes;
        for (const auto &[id, status] : changes)
            plan->before.emplace_back(id, statuses[id.toStdString()]);
    }
    QObject::disconnect(recording);
    if (plan->reaction.empty())
        plan->window.reset();
    return plan->window ? plan.get() : nullptr;
}

// What the session sends on one reaction (RunSession, RunClock): the interpreter's status
// notifications, the reaction, the turn's state change.
void announce(monitor::RunSession *session, const Changes &changes) {
    for (const auto &[id, status] : changes)
        emit session->nodeStatusChanged(id, status);
    emit session->reacted(session->controller().step(), session->controller().time());
    emit session->stateChanged();
}

// One reaction's status changes on a running plan, from the interpreter's notifications to
// the next idle turn (every Run-mode view caught up): the recorded reaction's changes are
// taken back untimed, then announced again, timed.
void BM_StudioStatusChangeOnOneReaction(benchmark::State &state) {
    RunningPlan *plan = runningPlan(static_cast<int>(state.range(0)));
    if (!plan) {
        state.SkipWithError("no generated plan in Run mode");
        return;
    }
    monitor::RunSession *session = plan->window->runMode()->session();
    for (auto _ : state) {
        announce(session, plan->before);
        untilIdle();
        QElapsedTimer reacting;
        reacting.start();
        announce(session, plan->reaction);
        untilIdle();
        state.SetIterationTime(reacting.nsecsElapsed() / 1e9);
    }
    state.counters["changes"] = static_cast<double>(plan->reaction.size());
}
BENCHMARK(BM_StudioStatusChangeOnOneReaction)
    ->Arg(50000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv) {
    return bench::runQtBenchmarks(argc, argv, [] {
        openPlans().clear();
        runningPlans().clear();
    });
}
