#include "alternative_plans.h"
#include "cli/cli_commands.h"
#include "control/embedded_run.h"
#include "kb/world_file.h"
#include "lang/analysis.h"
#include "sim/explorer.h"
#include "sim/simulation_csv.h"
#include "sim/svg_chart.h"
#include "test_support.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <sstream>
#include <unistd.h>

using namespace yalta;
using namespace yalta::test;

namespace {

using test::kEmptyWorld;
using test::kNoGoodBranch;
using test::kOneGoodBranch;

// A checked plan and its simulator over a world (the embedded one by default).
struct Simulation {
    std::shared_ptr<lang::Program> program;
    std::unique_ptr<sim::Simulator> simulator;
};

Simulation simulation(const std::string &planText,
                      const std::string &worldText,
                      sim::SimOptions options = {},
                      const std::string &script = "") {
    lang::Analysis analysis = lang::analyze(planText);
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    Result<kb::WorldFile> world = kb::readWorldFile(worldText);
    EXPECT_TRUE(world) << (world ? "" : world.error());
    std::optional<script::EnvironmentScript> environment;
    if (!script.empty()) {
        Result<script::EnvironmentScript> parsed = script::parseEnvironmentScript(script);
        EXPECT_TRUE(parsed) << (parsed ? "" : parsed.error());
        environment = parsed.value();
    }
    auto program = std::make_shared<lang::Program>(std::move(analysis.program));
    auto simulator = std::make_unique<sim::Simulator>(
        program, kb::worldJson(world.value().kb, world.value().faults), environment, options);
    return {program, std::move(simulator)};
}

sim::SimulationResult simulate(const Simulation &s) {
    Result<sim::Execution> run = s.simulator->run();
    EXPECT_TRUE(run) << (run ? "" : run.error());
    return run ? run.value().result : sim::SimulationResult{};
}

const sim::ActionInterval &interval(const sim::SimulationResult &r, const std::string &name) {
    for (const sim::ActionInterval &a : r.actions)
        if (a.name == name)
            return a;
    ADD_FAILURE() << "no interval for " << name;
    static const sim::ActionInterval none;
    return none;
}

const sim::FactTimeline *timeline(const sim::SimulationResult &r, const std::string &text) {
    for (const sim::FactTimeline &f : r.facts)
        if (kb::factText(f.fact) == text)
            return &f;
    return nullptr;
}

// check needs done_a before longer ends: slow takes [2, 10] s, longer [1, 5] s; only
// slow at its minimum and longer at its maximum put slow's end first.
const char *const kDurations = R"((yalta 1)
(relation done 1)
(class slow (kind atomic) (duration 2 10) (effects (add (done "a"))))
(class longer (kind atomic) (duration 1 5))
(class check (kind atomic) (duration 1 1) (pre (done "a")))
(action a slow)
(action b longer)
(action c check)
(plan p (params)
  (par none (seq (act ActAtom a)) (seq (act ActAtom b) (act ActAtom c)))))";

// A plan that never ends: a loop whose condition always holds.
const char *const kForever = R"((yalta 1)
(class step (kind atomic) (duration 1 1))
(action a step)
(plan p (params) (seq (tq (condition T) (seq (act ActAtom a))))))";

// Six alternatives; `ready` needs branch 2 of the first (checked right after it, or, with
// checkAtEnd, after the last), and every other branch is harmless.
std::string sixAlternatives(bool checkAtEnd) {
    std::string text = "(yalta 1)\n(relation ready 1)\n"
                       "(class make (kind atomic) (params what) (duration 1 2)"
                       " (effects (add (ready what))))\n"
                       "(class idle (kind atomic) (duration 1 2))\n"
                       "(class use (kind atomic) (params what) (duration 1 1) (pre (ready what)))\n"
                       "(action wrong idle)\n(action right make (what \"x\"))\n"
                       "(action check use (what \"x\"))\n";
    std::string body = "(alt 1 (seq (act ActAtom wrong)) (seq (act ActAtom right)))";
    if (!checkAtEnd)
        body += "(act ActAtom check)";
    for (int k = 2; k <= 6; ++k) {
        std::string n = std::to_string(k);
        text += "(action p" + n + " idle)\n(action q" + n + " idle)\n";
        body += "(alt " + n + " (seq (act ActAtom p" + n + ")) (seq (act ActAtom q" + n + ")))";
    }
    if (checkAtEnd)
        body += "(act ActAtom check)";
    return text + "(plan p (params) (seq " + body + "))\n";
}

// A loop that chooses at each iteration and never ends.
const char *const kForeverChoosing = R"((yalta 1)
(class step (kind atomic) (duration 1 1))
(action a step)
(action b step)
(plan p (params)
  (seq (tq (condition T) (seq (alt 1 (seq (act ActAtom a)) (seq (act ActAtom b))))))))";

// The minimal well-formedness of XML the chart needs: every tag closed in order, quoted
// attributes, no stray '<' or '&' in text. On failure, error says where.
bool wellFormed(const std::string &xml, std::string &error) {
    std::vector<std::string> open;
    std::size_t i = 0;
    if (xml.rfind("<?xml", 0) == 0)
        i = xml.find("?>") + 2;
    while (i < xml.size()) {
        if (xml[i] == '&') {
            std::size_t semi = xml.find(';', i);
            std::string entity = xml.substr(i, semi - i + 1);
            if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;") {
                error = "bad entity at " + std::to_string(i);
                return false;
            }
            i = semi + 1;
            continue;
        }
        if (xml[i] != '<') {
            ++i;
            continue;
        }
        std::size_t end = i + 1;
        bool quoted = false;
        for (; end < xml.size() && (quoted || xml[end] != '>'); ++end) {
            if (xml[end] == '"')
                quoted = !quoted;
            else if (!quoted && xml[end] == '<') {
                error = "'<' inside a tag at " + std::to_string(end);
                return false;
            }
        }
        if (end >= xml.size()) {
            error = "unclosed tag at " + std::to_string(i);
            return false;
        }
        std::string tag = xml.substr(i + 1, end - i - 1);
        std::string name = tag.substr(0, tag.find_first_of(" \n/"));
        if (tag[0] == '/') {
            if (open.empty() || open.back() != tag.substr(1)) {
                error =
                    "</" + tag.substr(1) + "> closes <" + (open.empty() ? "" : open.back()) + ">";
                return false;
            }
            open.pop_back();
        } else if (tag.back() != '/') {
            open.push_back(name);
        }
        i = end + 1;
    }
    if (!open.empty())
        error = "<" + open.back() + "> is never closed";
    return open.empty();
}

std::size_t count(const std::string &text, const std::string &what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

} // namespace

TEST(Simulate, connectorsPlanRunsInTheOrderThePlanImplies) {
    Simulation s = simulation(readText(sourceDir() / "plans" / "connecteurs.yalta"),
                              control::defaultWorldText());
    sim::SimulationResult r = simulate(s);
    ASSERT_TRUE(r.completed()) << r.detail;
    EXPECT_TRUE(r.failures.empty());
    for (const char *arm : {"chercher_male", "chercher_femelle"}) {
        std::string a = arm;
        // the two fetches run in parallel; each composite's body in sequence
        EXPECT_EQ(interval(r, a).start, 0.0);
        EXPECT_LE(interval(r, a + ".aller_objet").end, interval(r, a + ".prendre_objet").start);
        EXPECT_LE(interval(r, a + ".prendre_objet").end, interval(r, a + ".aller_retour").start);
        EXPECT_EQ(interval(r, a + ".aller_retour").end, interval(r, a).end);
        EXPECT_LE(interval(r, a).end, interval(r, "assemblage").start);
    }
    // mid durations: aller (0.5 20) takes 10.25 s, prendre (0 5) 2.5 s
    EXPECT_DOUBLE_EQ(interval(r, "chercher_male.aller_objet").end, 10.25);
    EXPECT_DOUBLE_EQ(interval(r, "chercher_male").end, 23.0);
    const sim::ActionInterval &align = interval(r, "assemblage.aligner_objets");
    const sim::ActionInterval &insert = interval(r, "assemblage.inserer_objets");
    const sim::ActionInterval &turn = interval(r, "assemblage.tourner_objets");
    EXPECT_LE(align.end, insert.start);
    EXPECT_LE(insert.end, turn.start);
    const sim::ActionInterval &assembly = interval(r, "assemblage");
    for (const char *held : {"(holds \"bras1\" \"male\")", "(holds \"bras2\" \"femelle\")"}) {
        const sim::FactTimeline *f = timeline(r, held);
        ASSERT_NE(f, nullptr) << held;
        ASSERT_EQ(f->spans.size(), 1u);
        EXPECT_LE(f->spans[0].first, assembly.start) << held; // held before the assembly
        EXPECT_GE(f->spans[0].second, assembly.end) << held;  // and all through it
    }
    const sim::FactTimeline *assembled = timeline(r, "(assembled \"male\" \"femelle\")");
    ASSERT_NE(assembled, nullptr);
    ASSERT_EQ(assembled->spans.size(), 1u);
    EXPECT_DOUBLE_EQ(assembled->spans[0].first, turn.end);
    EXPECT_EQ(timeline(r, "(free \"bras1\")")->spans[0].second,
              interval(r, "chercher_male.prendre_objet").end);
}

TEST(Simulate, durationModesPickTheBounds) {
    std::string plan = readText(sourceDir() / "plans" / "connecteurs.yalta");
    sim::SimOptions minimum;
    minimum.durations = sim::DurationMode::Min;
    sim::SimOptions maximum;
    maximum.durations = sim::DurationMode::Max;
    // aller 0.5 + prendre 0 + aller 0.5, then 1 + 1 + 1; at the maximum 20 + 5 + 20, 10 + 8 + 5
    EXPECT_DOUBLE_EQ(simulate(simulation(plan, control::defaultWorldText(), minimum)).endTime, 4.0);
    EXPECT_DOUBLE_EQ(simulate(simulation(plan, control::defaultWorldText(), maximum)).endTime,
                     68.0);
}

TEST(Simulate, aFailedPreconditionTrapsAndEndsTheRun) {
    sim::SimulationResult r = simulate(simulation(kOneGoodBranch, kEmptyWorld));
    EXPECT_EQ(r.outcome, sim::SimOutcome::Trapped);
    ASSERT_EQ(r.failures.size(), 1u);
    EXPECT_EQ(r.failures[0].action, "use_b");
    EXPECT_EQ(r.failures[0].pre, "(ready what)");
    EXPECT_DOUBLE_EQ(r.failures[0].time, 1.5); // make_a took its mid duration
    EXPECT_EQ(r.branches.at("1"), 1);          // unanswered alternatives take branch 1
}

TEST(Simulate, theScriptAnswersAlternativesEventsAndAlarms) {
    std::string plan = R"((yalta 1)
(relation ready 1)
(event go "the operator says go")
(class make (kind atomic) (params what) (duration 1 2) (effects (add (ready what))))
(class use (kind atomic) (params what) (duration 1 1) (pre (ready what)))
(action make_a make (what "a"))
(action make_b make (what "b"))
(action use_b use (what "b"))
(plan p (params)
  (seq (react go) (alt 1 (seq (act ActAtom make_a)) (seq (act ActAtom make_b)))
    (act ActAtom use_b))))";
    Simulation s = simulation(plan, kEmptyWorld, {},
                              "at 4 send Revent(go)\n"
                              "on Qalt(1) send Ralt(1, 2)\n");
    sim::SimulationResult r = simulate(s);
    ASSERT_TRUE(r.completed()) << r.detail;
    EXPECT_DOUBLE_EQ(interval(r, "make_b").start, 4.0);
    EXPECT_DOUBLE_EQ(interval(r, "use_b").end, 6.5);
    // a script that terminates the trapped action lets the run go on past the failure
    Simulation forgiven = simulation(kOneGoodBranch, kEmptyWorld, {},
                                     "on Qalarm(use_b, pre) send Ract(use_b, terminate)\n");
    sim::SimulationResult f = simulate(forgiven);
    EXPECT_TRUE(f.completed()) << f.detail;
    EXPECT_EQ(f.failures.size(), 1u);
}

TEST(Simulate, exploreFindsTheOneGoodBranch) {
    sim::SimOptions options;
    options.chooseDurations = true;
    Simulation s = simulation(kOneGoodBranch, kEmptyWorld, options);
    Result<sim::ExploreResult> found = sim::Explorer(*s.simulator, 100).explore();
    ASSERT_TRUE(found);
    ASSERT_TRUE(found.value().found);
    EXPECT_EQ(found.value().executions, 2);
    EXPECT_EQ(found.value().shown.result.branches.at("1"), 2);
    EXPECT_TRUE(found.value().shown.result.failures.empty());
}

TEST(Simulate, exploreWithoutAGoodExecutionSaysWhyEachChoiceFailed) {
    sim::SimOptions options;
    options.chooseDurations = true;
    Simulation s = simulation(kNoGoodBranch, kEmptyWorld, options);
    Result<sim::ExploreResult> search = sim::Explorer(*s.simulator, 100).explore();
    ASSERT_TRUE(search);
    const sim::ExploreResult &r = search.value();
    EXPECT_FALSE(r.found);
    EXPECT_FALSE(r.budgetExhausted);
    ASSERT_EQ(r.failures.size(), 2u);
    for (int branch = 0; branch < 2; ++branch) {
        ASSERT_EQ(r.failures[branch].choices.size(), 1u);
        EXPECT_EQ(r.failures[branch].choices[0].chosen, branch);
        EXPECT_NE(r.failures[branch].why.find("(ready what) does not hold"), std::string::npos);
    }
}

TEST(Simulate, exploreCombinesTheMaximumOfOneActionWithTheMinimumOfAnother) {
    EXPECT_FALSE(simulate(simulation(kDurations, kEmptyWorld)).completed()); // mid: 6 > 3
    sim::SimOptions options;
    options.chooseDurations = true;
    Simulation s = simulation(kDurations, kEmptyWorld, options);
    Result<sim::ExploreResult> search = sim::Explorer(*s.simulator, 100).explore();
    ASSERT_TRUE(search);
    ASSERT_TRUE(search.value().found);
    const sim::SimulationResult &w = search.value().shown.result;
    EXPECT_DOUBLE_EQ(interval(w, "a").end, 2.0); // slow at its minimum
    EXPECT_DOUBLE_EQ(interval(w, "b").end, 5.0); // longer at its maximum
    EXPECT_LE(search.value().executions, 4);
}

TEST(Simulate, exploreDoesNotRerunExecutionsThatShareAFailingPrefix) {
    sim::SimOptions options;
    options.chooseDurations = true;
    // The failure comes before alternatives 2-6 are reached: one failed execution, then
    // the witness; the 31 other completions of the failing prefix are never run.
    Simulation early = simulation(sixAlternatives(false), kEmptyWorld, options);
    Result<sim::ExploreResult> pruned = sim::Explorer(*early.simulator, 1000).explore();
    ASSERT_TRUE(pruned && pruned.value().found);
    EXPECT_EQ(pruned.value().executions, 2);
    EXPECT_EQ(pruned.value().failures.at(0).choices.size(), 1u); // only alt 1 decided it
    // Checked at the end, every choice precedes the failure: the search enumerates the 32
    // completions of alt 1 -> 1 before it tries alt 1 -> 2.
    Simulation late = simulation(sixAlternatives(true), kEmptyWorld, options);
    Result<sim::ExploreResult> blind = sim::Explorer(*late.simulator, 1000).explore();
    ASSERT_TRUE(blind && blind.value().found);
    EXPECT_EQ(blind.value().executions, 33);
}

TEST(Simulate, exploreStopsBeforeTheNextExecutionWhenCancelled) {
    sim::SimOptions options;
    options.chooseDurations = true;
    Simulation late = simulation(sixAlternatives(true), kEmptyWorld, options);
    std::atomic<bool> cancel{true};
    Result<sim::ExploreResult> search = sim::Explorer(*late.simulator, 1000, &cancel).explore();
    ASSERT_TRUE(search);
    EXPECT_TRUE(search.value().cancelled);
    EXPECT_FALSE(search.value().found);
    EXPECT_EQ(search.value().executions, 0);
    cancel = false;
    search = sim::Explorer(*late.simulator, 1000, &cancel).explore();
    ASSERT_TRUE(search && search.value().found);
    EXPECT_FALSE(search.value().cancelled);
}

TEST(Simulate, everyExamplePlanSimulatesAndExploresWithoutError) {
    for (const std::filesystem::path &plan : filesIn(sourceDir() / "plans", ".yalta")) {
        sim::SimOptions options;
        options.maxSteps = 5000;
        options.chooseDurations = true;
        Simulation s = simulation(readText(plan), control::defaultWorldText(), options);
        Result<sim::ExploreResult> search = sim::Explorer(*s.simulator, 50).explore();
        EXPECT_TRUE(search) << plan;
        if (search && !search.value().found) {
            EXPECT_FALSE(search.value().failures.empty()) << plan;
        }
    }
}

TEST(Simulate, exploreKeepsToItsBudget) {
    sim::SimOptions options;
    options.chooseDurations = true;
    Simulation s = simulation(kNoGoodBranch, kEmptyWorld, options);
    Result<sim::ExploreResult> search = sim::Explorer(*s.simulator, 1).explore();
    ASSERT_TRUE(search);
    EXPECT_FALSE(search.value().found);
    EXPECT_TRUE(search.value().budgetExhausted);
    EXPECT_EQ(search.value().executions, 1);
}

TEST(Simulate, aPlanThatNeverEndsReachesTheLimit) {
    sim::SimOptions options;
    options.maxSteps = 500;
    sim::SimulationResult r = simulate(simulation(kForever, kEmptyWorld, options));
    EXPECT_EQ(r.outcome, sim::SimOutcome::Limit);
    EXPECT_NE(r.detail.find("step limit (500 reactions)"), std::string::npos) << r.detail;
    options.maxSteps = 100'000;
    options.maxTime = 30;
    sim::SimulationResult timed = simulate(simulation(kForever, kEmptyWorld, options));
    EXPECT_EQ(timed.outcome, sim::SimOutcome::Limit);
    EXPECT_LE(timed.endTime, 30.0);
}

TEST(Simulate, exploreStopsAtAnExecutionThatReachesTheLimit) {
    sim::SimOptions options;
    options.chooseDurations = true;
    options.maxSteps = 300;
    Simulation s = simulation(kForeverChoosing, kEmptyWorld, options);
    Result<sim::ExploreResult> search = sim::Explorer(*s.simulator, 10'000).explore();
    ASSERT_TRUE(search);
    EXPECT_FALSE(search.value().found);
    EXPECT_TRUE(search.value().limitReached);
    EXPECT_EQ(search.value().executions, 1);
    EXPECT_EQ(search.value().failures.at(0).outcome, sim::SimOutcome::Limit);
}

TEST(Simulate, svgChartIsWellFormedWithARowPerActionAndPerFact) {
    Simulation s = simulation(readText(sourceDir() / "plans" / "connecteurs.yalta"),
                              control::defaultWorldText());
    sim::SimulationResult r = simulate(s);
    std::string svg = sim::svgChart(*s.program, r);
    std::string error;
    EXPECT_TRUE(wellFormed(svg, error)) << error;
    std::set<std::string> names;
    for (const sim::ActionInterval &a : r.actions)
        names.insert(a.name);
    EXPECT_EQ(count(svg, "<g class=\"row action\">"), names.size());
    EXPECT_EQ(count(svg, "<g class=\"row fact\">"), r.facts.size());
    // the two par branches, the plan, the facts
    EXPECT_EQ(count(svg, "<g class=\"row group\">"), 4u);
    EXPECT_NE(svg.find("&quot;male&quot;"), std::string::npos);

    std::string trapped = sim::svgChart(*simulation(kOneGoodBranch, kEmptyWorld).program,
                                        simulate(simulation(kOneGoodBranch, kEmptyWorld)));
    EXPECT_TRUE(wellFormed(trapped, error)) << error;
    EXPECT_EQ(count(trapped, "class=\"failure\""), 1u);
    EXPECT_EQ(count(trapped, "<g class=\"row action\">"), 2u); // make_a, and use_b that failed
}

TEST(Simulate, csvHasOneLinePerIntervalSpanAndFailure) {
    sim::SimulationResult r = simulate(simulation(kOneGoodBranch, kEmptyWorld));
    EXPECT_EQ(sim::simulationCsv(r), "kind,name,start,end,detail\n"
                                     "action,make_a,0,1.5,\n"
                                     "fact,\"(ready \"\"a\"\")\",1.5,1.5,\n"
                                     "failure,use_b,1.5,1.5,(ready what)\n");
}

namespace {

class SimulateCli : public testing::Test {
protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path()
                / ("yalta-sim-" + std::to_string(::getpid()) + "-"
                   + testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    std::string write(const std::string &name, const std::string &text) {
        std::filesystem::path path = m_dir / name;
        std::ofstream(path, std::ios::binary) << text;
        return path.string();
    }
    int yalta(const std::vector<std::string> &args) {
        std::ostringstream out, err;
        int status = cli::runYalta(args, out, err);
        m_out = out.str();
        m_err = err.str();
        return status;
    }

    std::filesystem::path m_dir;
    std::string m_out;
    std::string m_err;
};

} // namespace

TEST_F(SimulateCli, jsonHasTheShapeOfTheContract) {
    std::string plan = (sourceDir() / "plans" / "connecteurs.yalta").string();
    EXPECT_EQ(yalta({"simulate", plan}), 0) << m_err;
    nlohmann::json doc = nlohmann::json::parse(m_out);
    EXPECT_EQ(doc["completed"], true);
    EXPECT_EQ(doc["actions"][0],
              (nlohmann::json{{"name", "chercher_male"}, {"start", 0.0}, {"end", 23.0}}));
    EXPECT_EQ(doc["facts"][0]["fact"], (nlohmann::json{"can_grasp", "bras1", "male"}));
    EXPECT_EQ(doc["facts"][0]["true"], (nlohmann::json::array({{0.0, 36.0}})));
    EXPECT_TRUE(doc["failures"].empty());
    EXPECT_FALSE(doc.contains("witness"));
    std::string svg = (m_dir / "c.svg").string();
    std::string csv = (m_dir / "c.csv").string();
    std::string json = (m_dir / "c.json").string();
    EXPECT_EQ(
        yalta({"simulate", plan, "--json", json, "--svg", svg, "--csv", csv, "--durations", "max"}),
        0);
    EXPECT_NE(m_out.find("completed at time 68"), std::string::npos) << m_out;
    EXPECT_TRUE(nlohmann::json::parse(readText(json))["completed"]);
    EXPECT_EQ(readText(svg).rfind("<?xml", 0), 0u);
    EXPECT_EQ(readText(csv).rfind("kind,name,start,end,detail\n", 0), 0u);
}

TEST_F(SimulateCli, exploreWritesTheWitnessOrExitsThreeWithTheFailures) {
    std::string world = write("w.json", kEmptyWorld);
    EXPECT_EQ(yalta({"simulate", write("one.yalta", kOneGoodBranch), "--world", world}), 3);
    EXPECT_NE(m_err.find("failure: use_b at 1.5"), std::string::npos) << m_err;
    EXPECT_EQ(
        yalta({"simulate", write("one.yalta", kOneGoodBranch), "--world", world, "--explore"}), 0)
        << m_err;
    EXPECT_EQ(nlohmann::json::parse(m_out)["witness"], (nlohmann::json{{"1", 2}}));
    EXPECT_NE(m_err.find("witness: alt 1 -> 2"), std::string::npos) << m_err;

    EXPECT_EQ(
        yalta({"simulate", write("none.yalta", kNoGoodBranch), "--world", world, "--explore"}), 3);
    EXPECT_NE(m_err.find("alt 1 -> 1: trapped: use_c trapped"), std::string::npos) << m_err;
    EXPECT_NE(m_err.find("alt 1 -> 2: trapped: use_c trapped"), std::string::npos) << m_err;
    EXPECT_NE(m_err.find("no good execution: every choice fails"), std::string::npos);
    nlohmann::json doc = nlohmann::json::parse(m_out);
    EXPECT_EQ(doc["completed"], false);
    EXPECT_EQ(doc["failures"][0],
              (nlohmann::json{{"action", "use_c"}, {"time", 1.5}, {"pre", "(ready what)"}}));
}

TEST_F(SimulateCli, badInputIsRefused) {
    std::string plan = write("one.yalta", kOneGoodBranch);
    std::string world = write("w.json", kEmptyWorld);
    // an event at a negative time: the script's line and column
    EXPECT_EQ(yalta({"simulate", plan, "--world", world, "--script",
                     write("s.env", "at -1 send Revent(go)\n")}),
              1);
    EXPECT_NE(m_err.find("s.env:1:"), std::string::npos) << m_err;
    EXPECT_NE(m_err.find("cannot be negative"), std::string::npos) << m_err;
    // budgets, modes and files
    for (const auto &args :
         std::vector<std::vector<std::string>>{{"simulate", plan, "--explore", "--budget", "0"},
                                               {"simulate", plan, "--budget", "-3"},
                                               {"simulate", plan, "--durations", "long"},
                                               {"simulate", plan, "--json"},
                                               {"simulate"},
                                               {"simulate", plan, plan},
                                               {"simulate", plan, "--frobnicate"}}) {
        EXPECT_EQ(yalta(args), 2) << args.back();
        EXPECT_NE(m_err.find("usage: yalta simulate"), std::string::npos);
    }
    EXPECT_EQ(yalta({"simulate", (m_dir / "missing.yalta").string()}), 1);
    EXPECT_EQ(yalta({"simulate", plan, "--world", write("bad.json", "{\"facts\": 3}")}), 1);
    EXPECT_NE(m_err.find("bad.json: error:"), std::string::npos) << m_err;
    // a plan that never ends: the limit is reached, and said
    EXPECT_EQ(yalta({"simulate", write("forever.yalta", kForever), "--world", world, "--max-steps",
                     "300"}),
              3);
    EXPECT_NE(m_err.find("limit at time"), std::string::npos) << m_err;
    EXPECT_NE(m_err.find("step limit (300 reactions)"), std::string::npos) << m_err;
    // explored, a long list of choices keeps its first and last ones
    EXPECT_EQ(yalta({"simulate", write("choosing.yalta", kForeverChoosing), "--world", world,
                     "--max-steps", "300", "--explore"}),
              3);
    EXPECT_NE(m_err.find("alt 1 -> 1, ... 88 more, alt 1 -> 1"), std::string::npos) << m_err;
    EXPECT_NE(m_err.find("the search stops there"), std::string::npos) << m_err;
}
