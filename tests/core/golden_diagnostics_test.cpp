// One folder per diagnostic of language.md §5 (tests/golden/diagnostics/<case>/plan.yalta).
// Each plan says what it expects inline, on the offending line:
//     (act ActAtom ghost) ; expect-error: unknown action 'ghost'
// The test checks that every expected diagnostic is reported at that line and that no
// other diagnostic is reported at all.

#include "lang/analysis.h"
#include "test_support.h"
#include "util/large_stack.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

struct Expectation {
    lang::Severity severity;
    int line;
    std::string text;
};

std::vector<Expectation> expectationsIn(const std::string &text) {
    std::vector<Expectation> found;
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        for (auto [marker, severity] : {std::pair{"; expect-error: ", lang::Severity::Error},
                                        std::pair{"; expect-warning: ", lang::Severity::Warning}}) {
            std::size_t at = line.find(marker);
            if (at == std::string::npos)
                continue;
            std::string expected = line.substr(at + std::string(marker).size());
            while (!expected.empty() && (expected.back() == ' ' || expected.back() == '\r'))
                expected.pop_back();
            found.push_back({severity, number, expected});
        }
    }
    return found;
}

class GoldenDiagnostics : public testing::TestWithParam<std::filesystem::path> {};

} // namespace

TEST_P(GoldenDiagnostics, reportsExactlyTheExpectedDiagnostics) {
    std::string text = readText(GetParam());
    std::vector<Expectation> expected = expectationsIn(text);
    ASSERT_FALSE(expected.empty()) << "a golden plan must expect at least one diagnostic";
    lang::Analysis analysis;
    runWithLargeStack([&] {
        analysis = lang::analyze(text);
        return 0;
    });
    std::vector<bool> matched(analysis.diagnostics.size(), false);
    for (const Expectation &e : expected) {
        bool found = false;
        for (std::size_t i = 0; i < analysis.diagnostics.size() && !found; ++i) {
            const lang::Diagnostic &d = analysis.diagnostics[i];
            if (!matched[i] && d.severity == e.severity && d.pos.line == e.line
                && d.message.find(e.text) != std::string::npos) {
                matched[i] = true;
                found = true;
            }
        }
        EXPECT_TRUE(found) << "line " << e.line << ": expected "
                           << (e.severity == lang::Severity::Error ? "error" : "warning") << " '"
                           << e.text << "'\nreported:\n"
                           << describe(analysis.diagnostics);
    }
    for (std::size_t i = 0; i < analysis.diagnostics.size(); ++i)
        EXPECT_TRUE(matched[i]) << "unexpected diagnostic: "
                                << lang::formatDiagnostic("plan.yalta", analysis.diagnostics[i]);
}

namespace {

std::vector<std::filesystem::path> goldenPlans() {
    return filesIn(sourceDir() / "tests" / "golden" / "diagnostics", ".yalta");
}

std::string caseName(const testing::TestParamInfo<std::filesystem::path> &info) {
    std::string name = info.param.parent_path().filename().string();
    for (char &c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

} // namespace

INSTANTIATE_TEST_SUITE_P(LanguageSection5,
                         GoldenDiagnostics,
                         testing::ValuesIn(goldenPlans()),
                         caseName);

TEST(GoldenDiagnosticsFolder, holdsOneCasePerDiagnostic) {
    EXPECT_GE(goldenPlans().size(), 60u);
}
