// The Simulation view (gui.md §4): the chart shows what core/sim computes, the search's
// witness or failures are listed, a bar selects its node, bad plans are refused.

#include "control/embedded_run.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "kb/world_file.h"
#include "lang/analysis.h"
#include "sim/simulation_json.h"
#include "sim/simulator.h"
#include "simulation/action_node.h"
#include "simulation/chart_failure_item.h"
#include "simulation/chart_view.h"
#include "simulation_fixture.h"
#include "util/files.h"

#include <QAction>
#include <QGraphicsSimpleTextItem>
#include <QLabel>
#include <QScrollBar>
#include <QTest>
#include <algorithm>
#include <tuple>

namespace yalta::simulation::test {

namespace {

using Interval = std::tuple<std::string, double, double>;

// The intervals of the JSON `yalta simulate` writes for the plan file, in its order.
std::vector<Interval> jsonIntervals(const std::string &path, sim::DurationMode mode) {
    Result<std::string> text = readFile(path);
    EXPECT_TRUE(text);
    lang::Analysis analysis = lang::analyze(text.value());
    Result<kb::WorldFile> world = kb::readWorldFile(control::defaultWorldText());
    EXPECT_TRUE(world);
    sim::SimOptions options;
    options.durations = mode;
    auto program = std::make_shared<lang::Program>(std::move(analysis.program));
    sim::Simulator simulator(program, kb::worldJson(world.value().kb, world.value().faults),
                             std::nullopt, options);
    Result<sim::Execution> run = simulator.run();
    EXPECT_TRUE(run);
    nlohmann::json json = nlohmann::json::parse(sim::simulationJson(run.value().result, nullptr));
    std::vector<Interval> intervals;
    for (const nlohmann::json &a : json.at("actions"))
        intervals.emplace_back(a.at("name").get<std::string>(), a.at("start").get<double>(),
                               a.at("end").get<double>());
    return intervals;
}

} // namespace

TEST_F(SimulationFixture, connecteursChartShowsExactlyTheIntervalsOfTheJson) {
    for (sim::DurationMode mode : {sim::DurationMode::Mid, sim::DurationMode::Max}) {
        openFile(planPath("connecteurs.yalta"));
        dock()->setDurations(mode);
        simulate(false);
        std::vector<Interval> shown;
        for (ChartBarItem *b : bars(ChartBarItem::Kind::Action))
            shown.emplace_back(b->label().toStdString(), b->start(), b->end());
        std::vector<Interval> expected =
            jsonIntervals(planPath("connecteurs.yalta").toStdString(), mode);
        ASSERT_FALSE(expected.empty());
        // Rows group the intervals by par branch: compare as sets of (name, start, end).
        std::sort(shown.begin(), shown.end());
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(shown, expected) << sim::durationModeName(mode);
        EXPECT_TRUE(chart()->result().completed());
        EXPECT_TRUE(
            witness().contains(QStringLiteral("every precondition held: the plan completes")));
        EXPECT_TRUE(dock()->statusLabel()->text().startsWith(QStringLiteral("completed")))
            << dock()->statusLabel()->text().toStdString();
    }
}

TEST_F(SimulationFixture, hoverTellsTheIntervalAndTheFactTimes) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    ChartBarItem *go = bar(QStringLiteral("chercher_male.aller_objet"));
    ASSERT_NE(go, nullptr);
    const QString tip = go->toolTip();
    EXPECT_TRUE(tip.contains(QStringLiteral("start 0 s"))) << tip.toStdString();
    EXPECT_TRUE(tip.contains(QStringLiteral("duration ")));
    EXPECT_TRUE(tip.contains(QString::number(go->end()))) << tip.toStdString();
    std::vector<ChartBarItem *> facts = bars(ChartBarItem::Kind::Fact);
    ASSERT_FALSE(facts.empty());
    EXPECT_TRUE(facts.front()->toolTip().contains(QStringLiteral("true from")));
    EXPECT_TRUE(facts.front()->toolTip().contains(facts.front()->label()));
}

TEST_F(SimulationFixture, clickingAnActionBarSelectsItsNodeInTheDiagram) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    ChartBarItem *b = bar(QStringLiteral("chercher_femelle.prendre_objet"));
    ASSERT_NE(b, nullptr);
    ChartView *view = dock()->chartView();
    view->ensureVisible(b);
    const QPoint at = view->mapFromScene(b->rect().center());
    ASSERT_TRUE(view->viewport()->rect().contains(at));
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
    std::optional<std::string> id =
        actionNodeId(m_window->document()->program(), "chercher_femelle");
    ASSERT_TRUE(id);
    EXPECT_EQ(m_window->diagramPane()->scene()->selectedIds(), std::vector<std::string>{*id});
}

TEST_F(SimulationFixture, zoomInTimeWidensTheBars) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    ChartBarItem *b = bar(QStringLiteral("chercher_male.aller_objet"));
    ASSERT_NE(b, nullptr);
    const double before = b->end() - b->start();
    ASSERT_GT(before, 0);
    const double scale = chart()->pixelsPerSecond();
    dock()->chartView()->zoomIn();
    EXPECT_GT(chart()->pixelsPerSecond(), scale);
    b = bar(QStringLiteral("chercher_male.aller_objet"));
    EXPECT_NEAR(b->rect().width(), before * chart()->pixelsPerSecond(), 1e-6);
}

TEST_F(SimulationFixture, theTimeAxisIsLabelledWithRoundNumbers) {
    openText(kNoGoodBranch); // 1.5 s long: ticks every tenth of a second or so
    dock()->setWorldPath(writeFile(QStringLiteral("w.world.json"), kEmptyWorld));
    simulate(false);
    QStringList ticks;
    for (QGraphicsItem *item : chart()->items()) {
        auto *text = dynamic_cast<QGraphicsSimpleTextItem *>(item);
        bool number = false;
        if (text)
            text->text().toDouble(&number);
        if (number)
            ticks << text->text();
    }
    ASSERT_GE(ticks.size(), 3) << ticks.join(' ').toStdString();
    EXPECT_TRUE(std::any_of(ticks.begin(), ticks.end(), [](const QString &tick) {
        return tick.toDouble() == 0.0;
    })) << ticks.join(' ').toStdString();
    for (const QString &tick : ticks)
        EXPECT_LE(tick.size(), 4) << tick.toStdString(); // "0.7", never "0.70000000000001"
}

TEST_F(SimulationFixture, exploreShowsTheWitnessWhenOnlyOneBranchWorks) {
    openText(kOneGoodBranch);
    dock()->setWorldPath(writeFile(QStringLiteral("w.world.json"), kEmptyWorld));
    simulate(true);
    EXPECT_TRUE(witness().contains(QStringLiteral("witness: alt 1 -> 2")))
        << witness().join("\n").toStdString();
    EXPECT_TRUE(dock()->statusLabel()->text().contains(QStringLiteral("a good execution exists")));
    EXPECT_NE(bar(QStringLiteral("make_b")), nullptr);
    EXPECT_EQ(bar(QStringLiteral("make_a")), nullptr);
    EXPECT_NE(bar(QStringLiteral("use_b")), nullptr);
    EXPECT_TRUE(chart()->failureMarks().empty());
}

TEST_F(SimulationFixture, exploreWithoutWitnessListsWhyEachChoiceFails) {
    openText(kNoGoodBranch);
    dock()->setWorldPath(writeFile(QStringLiteral("w.world.json"), kEmptyWorld));
    simulate(true);
    const QStringList lines = witness();
    ASSERT_EQ(lines.size(), 2) << lines.join("\n").toStdString();
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("alt 1 -> 1: trapped")))
        << lines[0].toStdString();
    EXPECT_TRUE(lines[1].startsWith(QStringLiteral("alt 1 -> 2: trapped")))
        << lines[1].toStdString();
    EXPECT_TRUE(dock()->statusLabel()->text().contains(QStringLiteral("no good execution")));
    // The first execution is drawn, its failed precondition marked on use_c's row.
    ASSERT_EQ(chart()->failureMarks().size(), 1u);
    EXPECT_EQ(chart()->failureMarks().front()->failure().action, "use_c");
    EXPECT_TRUE(
        chart()->failureMarks().front()->toolTip().contains(QStringLiteral("(ready what)")));
}

TEST_F(SimulationFixture, aPlanWithErrorsIsRefusedWithTheReason) {
    openText(editor::test::kUnknownClassPlan);
    const Status started = dock()->simulate(false);
    ASSERT_FALSE(started.ok());
    EXPECT_NE(started.error().find("the plan has errors"), std::string::npos) << started.error();
    EXPECT_NE(started.error().find("nosuch"), std::string::npos) << started.error();
    EXPECT_FALSE(dock()->isRunning());
    EXPECT_TRUE(dock()->statusLabel()->text().contains(QStringLiteral("the plan has errors")));
    EXPECT_FALSE(chart()->hasResult());
}

TEST_F(SimulationFixture, aBadWorldOrScriptIsRefusedWithItsPlace) {
    openFile(planPath("connecteurs.yalta"));
    dock()->setWorldPath(writeFile(QStringLiteral("bad.world.json"), "{\"objects\": 3}"));
    Status started = dock()->simulate(false);
    ASSERT_FALSE(started.ok());
    EXPECT_NE(started.error().find("bad.world.json: error: "), std::string::npos)
        << started.error();
    dock()->setWorldPath({});
    dock()->setScriptPath(writeFile(QStringLiteral("bad.env"), "on Qact(*, pre) sned x\n"));
    started = dock()->simulate(false);
    ASSERT_FALSE(started.ok());
    EXPECT_NE(started.error().find("bad.env:1:"), std::string::npos) << started.error();
}

TEST_F(SimulationFixture, cancelStopsALongExploration) {
    // 14 binary alternatives and a check at the end that nothing satisfies: a blind search
    // of 16,384 executions, stopped long before its end.
    std::string plan = "(yalta 1)\n(relation ready 1)\n"
                       "(class idle (kind atomic) (duration 1 2))\n"
                       "(class use (kind atomic) (params what) (duration 1 1) (pre (ready what)))\n"
                       "(action check use (what \"x\"))\n";
    std::string body;
    for (int k = 1; k <= 14; ++k) {
        std::string n = std::to_string(k);
        plan += "(action p" + n + " idle)\n(action q" + n + " idle)\n";
        body += "(alt " + n + " (seq (act ActAtom p" + n + ")) (seq (act ActAtom q" + n + ")))";
    }
    plan += "(plan p (params) (seq " + body + " (act ActAtom check)))\n";
    openText(plan);
    dock()->setWorldPath(writeFile(QStringLiteral("w.world.json"), kEmptyWorld));
    dock()->setBudget(1'000'000);
    QSignalSpy finished(dock(), &SimulationDock::finished);
    ASSERT_TRUE(dock()->simulate(true).ok());
    EXPECT_TRUE(dock()->isRunning());
    EXPECT_TRUE(dock()->cancelAction()->isEnabled());
    dock()->cancel();
    ASSERT_TRUE(finished.wait(60'000));
    EXPECT_FALSE(dock()->isRunning());
    EXPECT_TRUE(dock()->statusLabel()->text().contains(QStringLiteral("cancelled")))
        << dock()->statusLabel()->text().toStdString();
    EXPECT_TRUE(dock()->runAction()->isEnabled());
}

TEST_F(SimulationFixture, theSimulateMenuRunsTheDocumentAndBringsTheViewForward) {
    openFile(planPath("connecteurs.yalta"));
    dock()->hide();
    auto *run = m_window->findChild<QAction *>(QStringLiteral("runSimulationAction"));
    ASSERT_NE(run, nullptr);
    QSignalSpy finished(dock(), &SimulationDock::finished);
    run->trigger();
    EXPECT_TRUE(dock()->isVisible());
    ASSERT_TRUE(finished.wait(60'000));
    EXPECT_TRUE(chart()->hasResult());
    EXPECT_FALSE(bars(ChartBarItem::Kind::Action).empty());
}

} // namespace yalta::simulation::test
