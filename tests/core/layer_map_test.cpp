// The layer map check (scripts/check-layers.py, run by .ci/run): the repository follows
// docs/architecture.md, and a tree whose include breaks its map fails the check, with
// the file and line of the include.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CheckRun {
    int status;
    std::string output;
};

CheckRun runCheck(const std::string &arguments) {
    const std::string command =
        "python3 " YALTA_SOURCE_DIR "/scripts/check-layers.py " + arguments + " 2>&1";
    CheckRun run{-1, {}};
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe)
        return run;
    char buffer[4096];
    while (size_t read = fread(buffer, 1, sizeof buffer, pipe))
        run.output.append(buffer, read);
    const int status = pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

void write(const fs::path &path, const std::string &text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

// A two-part tree: low may use nothing, high may use low; low includes high.
fs::path treeWhereLowIncludesHigh() {
    const fs::path root = fs::temp_directory_path() / "yalta-layer-map-test";
    fs::remove_all(root);
    write(root / "docs/architecture.md",
          "<!-- layer-map -->\n"
          "| part | folder | includes as | may use | libraries | why |\n"
          "| --- | --- | --- | --- | --- | --- |\n"
          "| low | `low` | `low/` | | | the bottom |\n"
          "| high | `high` | `high/` | low | | above low |\n"
          "<!-- /layer-map -->\n");
    write(root / "high/top.h", "#pragma once\n#include \"low/base.h\"\n");
    write(root / "low/base.h", "#pragma once\n#include <vector>\n#include \"high/top.h\"\n");
    write(root / "low/gui.cpp", "#include <QWidget>\n");
    return root;
}

} // namespace

TEST(LayerMap, theRepositoryFollowsItsMap) {
    const CheckRun run = runCheck("");
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("every include follows the layer map"), std::string::npos)
        << run.output;
}

TEST(LayerMap, anIncludeTheMapDoesNotAllowFailsWithItsFileAndLine) {
    const fs::path root = treeWhereLowIncludesHigh();
    const CheckRun run = runCheck("--root " + root.string());
    EXPECT_EQ(run.status, 1) << run.output;
    EXPECT_NE(run.output.find("low/base.h:3: part 'low' may not include 'high/top.h'"),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("low/gui.cpp:1: part 'low' may not use Qt"), std::string::npos)
        << run.output;
    // high including low is what the map allows: not reported.
    EXPECT_EQ(run.output.find("high/top.h:"), std::string::npos) << run.output;
    fs::remove_all(root);
}
