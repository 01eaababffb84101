#include "cli_run.h"
#include "test_support.h"
#include "util/files.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

class CliTest : public testing::Test {
protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path()
                / ("yalta-cli-" + std::to_string(::getpid()) + "-"
                   + testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    std::string write(const std::string &name, const std::string &text) {
        std::filesystem::path path = m_dir / name;
        std::ofstream(path, std::ios::binary) << text;
        return path.string();
    }

    std::filesystem::path m_dir;
};

const char *const kValid = "(class step (kind atomic))\n(action a step)\n"
                           "(plan p (params) (seq (act ActAtom a)))";

} // namespace

TEST_F(CliTest, helpAndVersion) {
    CliRun help = yaltaCli({"--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("yalta check FILE"), std::string::npos);
    CliRun version = yaltaCli({"--version"});
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.out, std::string("yalta ") + YALTA_VERSION + "\n");
}

TEST_F(CliTest, usageErrorsExitTwoWithAUsageLine) {
    for (const auto &args : std::vector<std::vector<std::string>>{{},
                                                                  {"frobnicate"},
                                                                  {"check"},
                                                                  {"fmt"},
                                                                  {"fmt", "--bogus", "x"},
                                                                  {"graph"},
                                                                  {"fmt", "--check", "-i", "x"}}) {
        CliRun r = yaltaCli(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("usage: yalta"), std::string::npos);
    }
}

TEST_F(CliTest, checkExitStatusesAndDiagnosticForm) {
    std::string good = write("good.yalta", kValid);
    std::string bad = write("bad.yalta", "(plan p (params) (seq (act ActAtom ghost)))");
    EXPECT_EQ(yaltaCli({"check", good}).status, 0);
    CliRun r = yaltaCli({"check", good, bad});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, bad + ":1:36: error: unknown action 'ghost'\n");
    CliRun missing = yaltaCli({"check", (m_dir / "nope.yalta").string()});
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
}

TEST_F(CliTest, warningsAloneExitZero) {
    std::string path = write("w.yalta", std::string(kValid) + "\n(event unused_event \"x\")");
    CliRun r = yaltaCli({"check", path});
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.err.find("warning: unused event 'unused_event'"), std::string::npos);
}

TEST_F(CliTest, aFileOverSixtyFourMebibytesIsRefusedWithAPosition) {
    std::string path = (m_dir / "huge.yalta").string();
    {
        std::ofstream out(path, std::ios::binary);
        std::string block(1 << 20, ' ');
        for (int i = 0; i < 65; ++i)
            out << block;
    }
    CliRun r = yaltaCli({"check", path});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, path + ":1:1: error: file larger than 64 MiB: the file is refused\n");
}

TEST_F(CliTest, fmtPrintsChecksAndRewritesAtomically) {
    std::string path = write("p.yalta", kValid);
    CliRun printed = yaltaCli({"fmt", path});
    EXPECT_EQ(printed.status, 0);
    EXPECT_EQ(printed.out, "(class step (kind atomic))\n\n(action a step)\n\n"
                           "(plan p (params) (seq (act ActAtom a)))\n");
    EXPECT_EQ(yaltaCli({"fmt", "--check", path}).status, 1);
    EXPECT_EQ(yaltaCli({"fmt", "-i", path}).status, 0);
    EXPECT_EQ(readText(path), printed.out);
    EXPECT_EQ(yaltaCli({"fmt", "--check", path}).status, 0);
    // No temporary file is left beside it.
    int entries = 0;
    for ([[maybe_unused]] const auto &e : std::filesystem::directory_iterator(m_dir))
        ++entries;
    EXPECT_EQ(entries, 1);
}

TEST_F(CliTest, fmtRefusesASyntaxErrorAndLeavesTheFileAlone) {
    std::string text = "(plan p (params) (seq (act ActAtom a))";
    std::string path = write("broken.yalta", text);
    CliRun r = yaltaCli({"fmt", "-i", path});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("to close '(' at line 1"), std::string::npos);
    EXPECT_EQ(readText(path), text);
    EXPECT_TRUE(yaltaCli({"fmt", path}).out.empty());
}

TEST_F(CliTest, graphDrawsEachParWithUndirectedWithEdges) {
    CliRun r = yaltaCli({"graph", (sourceDir() / "plans" / "synchronisation.yalta").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.rfind("digraph \"synchronisation\" {", 0), 0u);
    EXPECT_NE(r.out.find("\"plan 0.0/act1\" -> \"plan 0.0/act2\";"), std::string::npos);
    EXPECT_NE(r.out.find("\"plan 0.0/act1\" -> \"plan 0.0/act5\" [style=dashed"),
              std::string::npos);
    EXPECT_NE(r.out.find("\"plan 0.0/act2\" -> \"plan 0.0/act4\" [dir=none"), std::string::npos);
    EXPECT_EQ(r.out.find("\"plan 0.0/act4\" -> \"plan 0.0/act2\""), std::string::npos);
    std::string bad = write("dl.yalta", "(class s (kind atomic)) (action a s) (action b s)"
                                        "(sync G (before b a)) (plan p (params) (seq (par G "
                                        "(seq (act ActAtom a) (act ActAtom b)))))");
    CliRun dl = yaltaCli({"graph", bad});
    EXPECT_EQ(dl.status, 1);
    EXPECT_NE(dl.err.find("deadlock: a -> b -> a"), std::string::npos);
}

TEST_F(CliTest, graphCoversParsInsideCompositeBodies) {
    CliRun r = yaltaCli({"graph", (sourceDir() / "plans" / "nested_composites.yalta").string()});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("subgraph \"cluster class "), std::string::npos);
}

TEST(Files, atomicWriteReplacesAndKeepsTheModeOnFailureNothingChanges) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "yalta-files-test";
    std::filesystem::create_directories(dir);
    std::string path = (dir / "a.txt").string();
    ASSERT_TRUE(writeFileAtomically(path, "one"));
    ASSERT_TRUE(writeFileAtomically(path, "two"));
    EXPECT_EQ(readFile(path).value(), "two");
    Status failed = writeFileAtomically((dir / "missing" / "b.txt").string(), "x");
    EXPECT_FALSE(failed);
    EXPECT_NE(failed.error().find("cannot create"), std::string::npos);
    EXPECT_FALSE(readFile((dir / "nothing-here").string()));
    Result<std::string> folder = readFile(dir.string());
    EXPECT_FALSE(folder);
    std::filesystem::remove_all(dir);
}

TEST_F(CliTest, runWithAScriptCompletesAndWritesTheTrace) {
    std::string plan = write("p.yalta", kValid);
    std::string script = write("s.env", "on Qact(*, pre) send Ract($1, ok)\n"
                                        "on Qact(*, start) after 1 send Ract($1, end)\n");
    std::string trace = (m_dir / "t.jsonl").string();
    CliRun r = yaltaCli({"run", plan, "--no-world", "--script", script, "--trace", trace});
    EXPECT_EQ(r.status, 0) << r.err;
    std::string text = readText(trace);
    EXPECT_EQ(
        text.rfind(R"({"kind":"reaction","step":1,"time":0,"in":[],"out":[["Qact","a","pre",{}]])",
                   0),
        0u);
    EXPECT_NE(
        text.find(
            R"({"kind":"end","outcome":"completed","step":3,"time":1,"waiting":[],"undelivered":0})"),
        std::string::npos);
}

TEST_F(CliTest, runThatDoesNotCompleteExitsThreeWithTheTraceOnStdout) {
    std::string plan = write("p.yalta", kValid);
    CliRun r = yaltaCli({"run", plan, "--no-world"});
    EXPECT_EQ(r.status, 3);
    EXPECT_NE(r.out.find(R"("outcome":"stalled")"), std::string::npos);
    CliRun limited = yaltaCli({"run", plan, "--no-world", "--max-steps", "1", "--script",
                               write("s.env", "on Qact(*, pre) send Ract($1, ok)\n")});
    EXPECT_EQ(limited.status, 3);
    EXPECT_NE(limited.out.find(R"("outcome":"limit","step":1)"), std::string::npos);
}

TEST_F(CliTest, runReportsAMalformedScriptLineWithItsPosition) {
    std::string plan = write("p.yalta", kValid);
    std::string script = write("bad.env", "on Qact(*, pre) send Ract($1, ok)\non Qact(a send x\n");
    CliRun r = yaltaCli({"run", plan, "--no-world", "--script", script});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind(script + ":2:11: error: expected ',' or ')'", 0), 0u) << r.err;
    CliRun late = yaltaCli({"run", plan, "--no-world", "--script",
                            write("late.env", "on Qact(*, pre) send Ract($1, ok, $4)\n")});
    EXPECT_EQ(late.status, 1);
    EXPECT_EQ(late.err.rfind((m_dir / "late.env").string() + ":1:35: error: $4 is past", 0), 0u)
        << late.err;
    EXPECT_NE(late.out.find(R"("step":1)"), std::string::npos); // the trace so far is kept
}

TEST_F(CliTest, runUsageErrors) {
    std::string plan = write("p.yalta", kValid);
    EXPECT_EQ(yaltaCli({"run"}).status, 2);
    EXPECT_EQ(yaltaCli({"run", plan, "--max-steps", "zero", "--no-world"}).status, 2);
    EXPECT_EQ(yaltaCli({"run", plan, "--frobnicate"}).status, 2);
    EXPECT_EQ(yaltaCli({"run", plan, "--no-world", "--world", plan}).status, 2);
    EXPECT_EQ(yaltaCli({"run", write("bad.yalta", "(plan"), "--no-world"}).status, 1);
    EXPECT_EQ(yaltaCli({"run", plan, "--no-world", "--stop-at-step", "2"}).status, 2);
    EXPECT_EQ(yaltaCli({"run", plan, "--no-world", "--stop-at-step", "-1", "--checkpoint",
                        (m_dir / "c.yalta").string()})
                  .status,
              2);
}

// --checkpoint and --stop-at-step (cli.md §1): the run stops as limit, its checkpoint is
// a plan file, and running it with the same script continues where it stopped.
TEST_F(CliTest, runStopsAtAStepAndItsCheckpointContinues) {
    std::string plan = write("p.yalta", kValid);
    std::string script = write("s.env", "on Qact(*, pre) send Ract($1, ok)\n"
                                        "on Qact(*, start) after 2 send Ract($1, end)\n");
    std::string checkpoint = (m_dir / "c.yalta").string();
    CliRun first = yaltaCli({"run", plan, "--no-world", "--script", script, "--stop-at-step", "2",
                             "--checkpoint", checkpoint});
    EXPECT_EQ(first.status, 3);
    EXPECT_NE(first.out.find(R"("outcome":"limit","step":2)"), std::string::npos) << first.out;
    EXPECT_EQ(yaltaCli({"check", checkpoint}).status, 0);
    CliRun rest = yaltaCli({"run", checkpoint, "--no-world", "--script", script});
    EXPECT_EQ(rest.status, 0) << rest.err;
    EXPECT_EQ(
        rest.out.rfind(R"({"kind":"reaction","step":3,"time":2,"in":[["Ract","a","end"]])", 0), 0u)
        << rest.out;
    EXPECT_EQ(rest.err, "");
    // Without its script's progress the run recovers: the action asks again, and says so.
    CliRun recovered = yaltaCli({"run", checkpoint, "--no-world"});
    EXPECT_EQ(recovered.status, 3);
    EXPECT_NE(recovered.out.find(R"("out":[["Qact","a","start",{}]])"), std::string::npos)
        << recovered.out;
    EXPECT_NE(recovered.err.find("recovery"), std::string::npos);
    // A context that does not fit its term is an error at its place in the file.
    std::string broken = write("broken.yalta", std::string(kValid) + "\n(checkpoint (step 1))");
    CliRun bad = yaltaCli({"run", broken, "--no-world"});
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(bad.err.rfind(broken + ":3:18: error: the checkpoint lists 0 node ids", 0), 0u)
        << bad.err;
}

// Without --no-world the plan runs against the embedded world (cli.md §1); --world
// replaces it, and a malformed world file is refused with its JSON path.
TEST_F(CliTest, runUsesTheEmbeddedWorldOrTheOneGiven) {
    std::string plan = write("p.yalta", kValid);
    CliRun embedded = yaltaCli({"run", plan});
    EXPECT_EQ(embedded.status, 0) << embedded.err;
    EXPECT_NE(embedded.out.find(R"("outcome":"completed")"), std::string::npos) << embedded.out;
    std::string world = write("w.world.json", R"({"classes": {"arm": {}}, "objects": {
        "bras1": {"class": "arm", "effector": true, "position": [0, 0, "up"]}}})");
    CliRun bad = yaltaCli({"run", plan, "--world", world});
    EXPECT_EQ(bad.status, 1);
    EXPECT_EQ(bad.err.rfind(world + ": error: /objects/bras1/position/2:", 0), 0u) << bad.err;
    EXPECT_EQ(bad.out, ""); // nothing ran
    CliRun connectors = yaltaCli({"run", (sourceDir() / "plans" / "connecteurs.yalta").string()});
    EXPECT_EQ(connectors.status, 0) << connectors.err;
    EXPECT_NE(connectors.out.find(R"x("subject":"(assembled \"male\" \"femelle\")")x"),
              std::string::npos);
}

// Against the world (cli.md --checkpoint): C.yalta holds the plan with its states and the
// controller's, C.world.json beside it the KB and the world; both continue the run exactly.
TEST_F(CliTest, aRunAgainstTheWorldStopsAndContinuesFromItsCheckpointAndWorldFile) {
    std::string plan = (sourceDir() / "plans" / "connecteurs.yalta").string();
    CliRun whole = yaltaCli({"run", plan});
    ASSERT_EQ(whole.status, 0) << whole.err;
    std::string checkpoint = (m_dir / "mid.yalta").string();
    CliRun first = yaltaCli({"run", plan, "--stop-at-step", "6", "--checkpoint", checkpoint});
    EXPECT_EQ(first.status, 3) << first.err;
    std::string world = (m_dir / "mid.world.json").string();
    ASSERT_TRUE(std::filesystem::exists(world));
    EXPECT_EQ(yaltaCli({"check", checkpoint}).status, 0);
    CliRun rest = yaltaCli({"run", checkpoint, "--world", world});
    EXPECT_EQ(rest.status, 0) << rest.err;
    EXPECT_EQ(rest.err, "");
    // The two halves are the whole trace, but for the first half's end line.
    std::string head = first.out.substr(0, first.out.rfind("{\"kind\":\"end\""));
    EXPECT_EQ(head + rest.out, whole.out);
    // Against the embedded world instead (no saved state), the run recovers and says so.
    CliRun recovered = yaltaCli({"run", checkpoint});
    EXPECT_NE(recovered.out.find(R"("kind":"reaction","step":7)"), std::string::npos)
        << recovered.out;
    EXPECT_NE(recovered.err.find("recovery"), std::string::npos) << recovered.err;
}
