// Replays the fuzzer's corpus (tests/fuzz/corpus/) through the front end in the ordinary
// build, so that every input the fuzzer found stays handled: no crash (and under the
// ASan build no memory error), and the printer's laws on each input that parses.

#include "lang/analysis.h"
#include "lang/parser.h"
#include "lang/printer.h"
#include "test_support.h"
#include "util/large_stack.h"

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
