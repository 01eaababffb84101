#include "app/studio/studio_options.h"

#include <gtest/gtest.h>

namespace yalta::studio {
namespace {

Result<StudioOptions> parse(std::vector<std::string> args) {
    return parseStudioOptions(args);
}

TEST(StudioOptionsTest, NoArgumentsOpensAnEmptyPlan) {
    const Result<StudioOptions> options = parse({});
    ASSERT_TRUE(options.ok());
    EXPECT_TRUE(options.value().file.empty());
    EXPECT_FALSE(options.value().help || options.value().version || options.value().run);
}

TEST(StudioOptionsTest, ReadsEveryOption) {
    const Result<StudioOptions> options = parse(
        {"--run", "--world", "w.json", "--script=s.env", "plan.yalta", "--screenshot", "out.png"});
    ASSERT_TRUE(options.ok()) << options.error();
    EXPECT_TRUE(options.value().run);
    EXPECT_EQ(options.value().world, "w.json");
    EXPECT_EQ(options.value().script, "s.env");
    EXPECT_EQ(options.value().file, "plan.yalta");
    EXPECT_EQ(options.value().screenshot, "out.png");
}

TEST(StudioOptionsTest, ReadsTheTraceToReplay) {
    const Result<StudioOptions> options = parse({"plan.yalta", "--replay", "run.jsonl"});
    ASSERT_TRUE(options.ok()) << options.error();
    EXPECT_EQ(options.value().replay, "run.jsonl");
    EXPECT_FALSE(options.value().run);
    EXPECT_FALSE(parse({"plan.yalta", "--replay"}).ok());
}

TEST(StudioOptionsTest, HelpAndVersion) {
    EXPECT_TRUE(parse({"--help"}).value().help);
    EXPECT_TRUE(parse({"-h"}).value().help);
    EXPECT_TRUE(parse({"--version"}).value().version);
    EXPECT_EQ(studioHelp().rfind(studioUsage(), 0), 0u);
}

TEST(StudioOptionsTest, DoubleDashEndsTheOptions) {
    const Result<StudioOptions> options = parse({"--", "-odd.yalta"});
    ASSERT_TRUE(options.ok()) << options.error();
    EXPECT_EQ(options.value().file, "-odd.yalta");
}

TEST(StudioOptionsTest, UsageErrorsSayWhatIsWrong) {
    const Result<StudioOptions> unknown = parse({"--frobnicate"});
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().find("--frobnicate"), std::string::npos);

    const Result<StudioOptions> missing = parse({"plan.yalta", "--screenshot"});
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("--screenshot"), std::string::npos);

    EXPECT_FALSE(parse({"--world="}).ok());
    EXPECT_FALSE(parse({"--run=yes"}).ok());
    EXPECT_FALSE(parse({"a.yalta", "b.yalta"}).ok());
}

} // namespace
} // namespace yalta::studio
