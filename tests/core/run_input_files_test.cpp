// The files a run reads besides its plan, as the studio reads them: each refusal names
// its file, placed where it has a place.

#include "control/run_input_files.h"
#include "util/located_error.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

namespace yalta::control {
namespace {

class RunInputFilesTest : public testing::Test {
protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path()
                / ("yalta-inputs-" + std::to_string(::getpid()) + "-"
                   + testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    std::string write(const std::string &name, const std::string &text) {
        const std::filesystem::path path = m_dir / name;
        std::ofstream(path, std::ios::binary) << text;
        return path.string();
    }

    std::filesystem::path m_dir;
};

TEST_F(RunInputFilesTest, aScriptIsReadOrRefusedAtItsLine) {
    const Result<script::EnvironmentScript> good =
        readScriptFile(write("good.env", "at 1 send Revent(e)\n"));
    ASSERT_TRUE(good.ok()) << good.error();
    const std::string bad = write("bad.env", "at 1 send Revent(e)\nat 2 nonsense\n");
    const Result<script::EnvironmentScript> refused = readScriptFile(bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().rfind(bad + ":2:", 0), 0u) << refused.error();
    EXPECT_NE(refused.error().find(": error: "), std::string::npos) << refused.error();
    const Result<script::EnvironmentScript> missing = readScriptFile((m_dir / "none.env").string());
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().find("cannot open"), std::string::npos) << missing.error();
}

TEST_F(RunInputFilesTest, aWorldIsTheEmbeddedOneOrAFileRefusedWithItsJsonPath) {
    const Result<kb::WorldFile> embedded = readWorldFileOrEmbedded("");
    ASSERT_TRUE(embedded.ok()) << embedded.error();
    const std::string bad = write("bad.world.json", "{\"effectors\": 3}\n");
    const Result<kb::WorldFile> refused = readWorldFileOrEmbedded(bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().rfind(bad + ": error: /effectors", 0), 0u) << refused.error();
}

TEST(LocatedErrorTest, aPlaceGoesBetweenTheFileAndTheWordError) {
    EXPECT_EQ(locatedError("s.env", "3:7: unknown word"), "s.env:3:7: error: unknown word");
    EXPECT_EQ(locatedError("s.env", "no place"), "s.env: error: no place");
}

} // namespace
} // namespace yalta::control
