#include "lang/parser.h"
#include "lang/printer.h"
#include "test_support.h"
#include "util/large_stack.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace yalta::lang;
using namespace yalta::test;

// fmt(fmt(x)) == fmt(x) and parse(fmt(x)) == parse(x), over every plan of the project
// that parses (the golden folders hold broken ones too: those are skipped here and
// checked by the diagnostics test).
TEST(Printer, idempotentAndFaithfulOnEveryPlanFile) {
    std::vector<std::filesystem::path> files = allPlanFiles();
    ASSERT_GE(files.size(), 6u);
    int printed = 0;
    for (const auto &path : files) {
        SCOPED_TRACE(path.string());
        yalta::runWithLargeStack([&] {
            ParseResult original = parse(readText(path));
            if (!original.diagnostics.empty())
                return 0;
            std::string once = print(original.program);
            ParseResult reparsed = parse(once);
            EXPECT_TRUE(reparsed.diagnostics.empty()) << describe(reparsed.diagnostics);
            EXPECT_TRUE(reparsed.program == original.program) << once;
            EXPECT_EQ(print(reparsed.program), once);
            ++printed;
            return 0;
        });
    }
    EXPECT_GE(printed, 6);
}

TEST(Printer, plansInTheRepositoryAreCanonical) {
    for (const auto &path : filesIn(sourceDir() / "plans", ".yalta")) {
        SCOPED_TRACE(path.string());
        std::string text = readText(path);
        EXPECT_EQ(print(parse(text).program), text);
    }
}

TEST(Printer, canonicalLayout) {
    std::string text = "(plan synchronisation (params) (seq (par G1 (seq (act ActAtom act1) "
                       "(act ActAtom act2)) (seq (act ActAtom act3) (act ActAtom act4)))))"
                       "(sync G1 (with act2 act4)) (action act1 step) (class step (kind atomic) "
                       "(duration 1 3)) (yalta 1)";
    EXPECT_EQ(print(parse(text).program), R"((yalta 1)

(class step (kind atomic) (duration 1 3))

(action act1 step)

(sync G1 (with act2 act4))

(plan synchronisation
  (params)
  (seq
    (par G1
      (seq (act ActAtom act1) (act ActAtom act2))
      (seq (act ActAtom act3) (act ActAtom act4)))))
)");
}

TEST(Printer, shortListsStayOnOneLineUpToOneHundredColumns) {
    // (condition c (free "xx...x")) padded to a given width, closing parentheses included.
    auto condition = [](std::size_t width) {
        std::string head = "(condition c (free \"";
        std::string tail = "\"))";
        return head + std::string(width - head.size() - tail.size(), 'x') + tail;
    };
    std::string relation = "(relation free 1)\n\n";
    std::string fits = condition(100);
    EXPECT_EQ(print(parse(fits).program), fits + "\n");
    std::string over = condition(101);
    std::string broken = print(parse(over).program);
    EXPECT_EQ(broken.substr(0, 14), "(condition c\n ");
    // The last line of a broken list carries its closers: they count too.
    std::string plan = "(plan p (params) (seq (act ActAtom " + std::string(60, 'a')
                       + ") (act ActAtom " + std::string(9, 'b') + ")))";
    std::string text = print(parse(plan).program);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        EXPECT_LE(line.size(), 100u) << line;
}

TEST(Printer, commentsSurviveWhereTheyStand) {
    std::string text = "; header comment\n(yalta 1)\n\n; the class\n(class step\n  (kind atomic)\n"
                       "  ; why this duration\n  (duration 1 3))\n\n(action a step)\n\n"
                       "(plan p\n  (params)\n  (seq\n    ; first the action\n"
                       "    (act ActAtom a)\n    ; trailing note\n  ))\n\n; end of file\n";
    ParseResult r = parse(text);
    ASSERT_TRUE(r.diagnostics.empty()) << describe(r.diagnostics);
    EXPECT_EQ(print(r.program), text);
}

TEST(Printer, statesAreWrittenOnlyWhenNotInitial) {
    ParseResult r = parse("(plan p (params) (seq (act ActAtom a nil) (act ActAtom b exec) "
                          "(alt begin 1 (seq nothing)) (alt await 2 (seq nothing))))");
    std::string text = print(r.program);
    EXPECT_NE(text.find("(act ActAtom a)"), std::string::npos);
    EXPECT_NE(text.find("(act ActAtom b exec)"), std::string::npos);
    EXPECT_NE(text.find("(alt 1 (seq nothing))"), std::string::npos);
    EXPECT_NE(text.find("(alt await 2 (seq nothing))"), std::string::npos);
}

TEST(Printer, numbersAndStringsReadBackTheSame) {
    ParseResult r = parse("(plan p (params (a 0.0005) (b 1e-12) (c -3) (d 2.5e20) (e 0.1) "
                          "(f \"tab\\there \\\"q\\\" \\\\ \\n\")) (seq nothing))");
    ASSERT_TRUE(r.diagnostics.empty());
    std::string text = print(r.program);
    EXPECT_NE(text.find("(a 0.0005)"), std::string::npos) << text;
    EXPECT_NE(text.find("(c -3)"), std::string::npos) << text;
    EXPECT_NE(text.find("(e 0.1)"), std::string::npos) << text;
    EXPECT_TRUE(parse(text).program == r.program);
}

TEST(Printer, printNodeGivesOneSubtree) {
    ParseResult r = parse("(plan p (params) (seq (par none ; both arms\n (seq (act ActAtom a)) "
                          "(seq (act ActAtom b)))))");
    EXPECT_EQ(printNode(r.program.plan->body.children[0]),
              "(par none\n  ; both arms\n  (seq (act ActAtom a))\n  (seq (act ActAtom b)))");
}
