// Run mode against issue 6's targets, in the real main window (offscreen unless told
// otherwise): on the report's §4.1 plan at 100x, and as fast as possible, the event loop
// never stalls for more than 50 ms (counter longest_gap_ms, the worst of the runs); on a
// 5,000-action plan one reaction's status changes reach the diagram (items recoloured,
// the dirty part repainted) in at most 2 ms, the reactions that change the root's status
// (a repaint of the whole plan) in one frame, 16 ms.

#include "app/studio/main_window.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram_pane.h"
#include "monitor/run_mode.h"
#include "monitor/run_session.h"
#include "plan_generator.h"
#include "qt_bench.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

using namespace yalta;

namespace {

const QString kConnecteurs = QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta");

// The main window in Run mode on a plan file, shown and painted once.
std::unique_ptr<studio::MainWindow> runWindow(const QString &path) {
    auto window = std::make_unique<studio::MainWindow>();
    if (!window->openFile(path).ok() || !window->startRun().ok())
        return nullptr;
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        return nullptr;
    QCoreApplication::processEvents();
    return window;
}

// Plays the run on its QTimer at a speed until it completes and returns the longest gap
// between two turns of the event loop meanwhile, in ms (the window must never freeze).
std::optional<double> longestGap(monitor::RunSession *session, double speed) {
    QEventLoop loop;
    QObject::connect(session, &monitor::RunSession::stateChanged, &loop, [&] {
        if (session->completed())
            loop.quit();
    });
    QTimer::singleShot(60000, &loop, &QEventLoop::quit);
    QElapsedTimer sinceLast;
    double longest = 0.0;
    QTimer probe;
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        longest = std::max(longest, static_cast<double>(sinceLast.restart()));
    });
    session->clock().setSpeed(speed);
    session->clock().play();
    sinceLast.start();
    probe.start();
    loop.exec();
    if (!session->completed())
        return std::nullopt;
    return longest;
}

// One whole run of the §4.1 plan per iteration, timed by the wall clock.
void runConnectorAssembly(benchmark::State &state, double speed) {
    double worst = 0.0;
    for (auto _ : state) {
        state.PauseTiming();
        std::unique_ptr<studio::MainWindow> window = runWindow(kConnecteurs);
        state.ResumeTiming();
        if (!window) {
            state.SkipWithError("cannot open the §4.1 plan in Run mode");
            return;
        }
        const std::optional<double> gap = longestGap(window->runMode()->session(), speed);
        if (!gap) {
            state.SkipWithError("the run did not complete");
            return;
        }
        worst = std::max(worst, *gap);
        state.PauseTiming();
        window.reset();
        state.ResumeTiming();
    }
    state.counters["longest_gap_ms"] = worst;
}

void BM_ConnectorAssemblyAt100x(benchmark::State &state) {
    runConnectorAssembly(state, 100.0);
}
BENCHMARK(BM_ConnectorAssemblyAt100x)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_ConnectorAssemblyFastest(benchmark::State &state) {
    runConnectorAssembly(state, monitor::RunClock::kFastest);
}
BENCHMARK(BM_ConnectorAssemblyFastest)->Iterations(3)->Unit(benchmark::kMillisecond);

using Changes = std::vector<std::pair<std::string, exec::NodeStatus>>;

// The status changes of the first reactions of a 5,000-action plan, recorded once: those
// that leave the root alone, and those that change it.
struct LargePlan {
    QTemporaryDir dir;
    std::unique_ptr<studio::MainWindow> window;
    std::vector<Changes> local;
    std::vector<Changes> root;
};

LargePlan *largePlan() {
    static LargePlan *plan = [] {
        auto *made = new LargePlan;
        const QString path =
            bench::writePlanFile(made->dir, QStringLiteral("big.yalta"), bench::generatePlan(5000));
        if (path.isEmpty())
            return made;
        made->window = runWindow(path);
        if (!made->window)
            return made;
        monitor::RunSession *session = made->window->runMode()->session();
        Changes changes;
        const QMetaObject::Connection recording =
            QObject::connect(session, &monitor::RunSession::nodeStatusChanged,
                             [&changes](const QString &id, exec::NodeStatus status) {
                                 changes.emplace_back(id.toStdString(), status);
                             });
        for (int i = 0; i < 30 && !session->completed(); ++i) {
            changes.clear();
            session->clock().step();
            QCoreApplication::processEvents();
            const bool touchesRoot = std::any_of(changes.begin(), changes.end(),
                                                 [](const auto &c) { return c.first == "0"; });
            if (!changes.empty())
                (touchesRoot ? made->root : made->local).push_back(changes);
        }
        QObject::disconnect(recording);
        return made;
    }();
    return plan;
}

// Each iteration takes one recorded reaction's changes off the diagram (untimed), then
// puts them back and lets the view repaint (timed).
void applyReactions(benchmark::State &state, const std::vector<Changes> &reactions) {
    LargePlan *plan = largePlan();
    if (!plan->window || reactions.empty()) {
        state.SkipWithError("no 5,000-action plan in Run mode");
        return;
    }
    editor::diagram::DiagramScene *scene = plan->window->diagramPane()->scene();
    std::size_t next = 0;
    std::size_t most = 0;
    for (auto _ : state) {
        const Changes &changes = reactions[next++ % reactions.size()];
        most = std::max(most, changes.size());
        for (const auto &[id, status] : changes)
            scene->setStatus(id, std::nullopt);
        QCoreApplication::processEvents();
        QElapsedTimer applying;
        applying.start();
        for (const auto &[id, status] : changes)
            scene->setStatus(id, status);
        QCoreApplication::processEvents();
        state.SetIterationTime(applying.nsecsElapsed() / 1e9);
    }
    state.counters["changes_max"] = static_cast<double>(most);
}

void BM_OneReactionsStatuses5000(benchmark::State &state) {
    applyReactions(state, largePlan()->local);
}
BENCHMARK(BM_OneReactionsStatuses5000)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_RootStatusChange5000(benchmark::State &state) {
    applyReactions(state, largePlan()->root);
}
BENCHMARK(BM_RootStatusChange5000)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv) {
    // The large plan's window goes before the QApplication.
    return bench::runQtBenchmarks(argc, argv, [] { delete largePlan(); });
}
