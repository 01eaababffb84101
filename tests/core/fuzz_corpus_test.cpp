// Replays the fuzzer's corpus (tests/fuzz/corpus/) through the front end in the ordinary
// build, so that every input the fuzzer found stays handled: no crash (and under the
// ASan build no memory error), and the printer's laws on each input that parses.

#include "exec/interpreter.h"
#include "lang/analysis.h"
#include "lang/parser.h"
#include "lang/printer.h"
#include "test_support.h"
#include "util/large_stack.h"

#include <cctype>
#include <gtest/gtest.h>

using namespace yalta;
using namespace yalta::test;

TEST(FuzzCorpus, everyInputKeepsThePrinterLaws) {
    std::vector<std::filesystem::path> inputs;
    for (const auto &entry :
         std::filesystem::directory_iterator(sourceDir() / "tests" / "fuzz" / "corpus"))
        if (entry.is_regular_file())
            inputs.push_back(entry.path());
    ASSERT_GE(inputs.size(), 1000u);
    int parsed = 0;
    for (const auto &path : inputs) {
        std::string text = readText(path);
        runWithLargeStack([&] {
            lang::Analysis analysis = lang::analyze(text);
            if (!analysis.syntaxOk)
                return 0;
            ++parsed;
            std::string once = lang::print(analysis.program);
            lang::ParseResult again = lang::parse(once);
            EXPECT_TRUE(again.diagnostics.empty()) << path << "\n" << describe(again.diagnostics);
            EXPECT_TRUE(again.program == analysis.program) << path;
            EXPECT_EQ(lang::print(again.program), once) << path;
            return 0;
        });
    }
    EXPECT_GT(parsed, 100);
}

// The checkpoint fuzzer's corpus (tests/fuzz/checkpoint-corpus/): each input that checks
// as a checkpoint resumes, exactly and in recovery, or is refused with a positioned error;
// a resumed run writes a checkpoint that checks.
TEST(FuzzCorpus, everyCheckpointResumesOrIsRefusedWithItsPlace) {
    int resumed = 0;
    int inputs = 0;
    for (const auto &entry : std::filesystem::directory_iterator(sourceDir() / "tests" / "fuzz"
                                                                 / "checkpoint-corpus")) {
        if (!entry.is_regular_file())
            continue;
        ++inputs;
        std::string text = readText(entry.path());
        runWithLargeStack([&] {
            lang::Analysis analysis = lang::analyze(text);
            if (!analysis.program.isCheckpoint() || lang::hasErrors(analysis.diagnostics))
                return 0;
            for (exec::ResumeMode mode : {exec::ResumeMode::Exact, exec::ResumeMode::Recovery}) {
                auto r = exec::Interpreter::resume(
                    std::make_shared<lang::Program>(analysis.program), mode);
                if (!r) {
                    EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(r.error()[0])))
                        << entry.path() << ": " << r.error();
                    continue;
                }
                ++resumed;
                for (int i = 0; i < 3 && !r.value()->completed(); ++i)
                    (void)r.value()->react({});
                lang::Analysis again = lang::analyze(lang::print(r.value()->checkpoint()));
                EXPECT_FALSE(lang::hasErrors(again.diagnostics)) << entry.path() << "\n"
                                                                 << describe(again.diagnostics);
            }
            return 0;
        });
    }
    EXPECT_GE(inputs, 50);
    EXPECT_GT(resumed, 50);
}
