#pragma once

#include "lang/analysis.h"
#include "lang/parser.h"

#include <filesystem>
#include <string>
#include <vector>

namespace yalta::test {

// The project's source folder (plans/, tests/golden/), set by CMake.
inline std::filesystem::path sourceDir() {
    return YALTA_SOURCE_DIR;
}

std::string readText(const std::filesystem::path &path);
std::vector<std::filesystem::path> filesIn(const std::filesystem::path &folder,
                                           const std::string &extension);
// Every plan file the printer tests run over: plans/ and the golden folders.
std::vector<std::filesystem::path> allPlanFiles();

// The golden trace folders (tests/golden/traces/<case>/), each with plan.yalta and
// script.env.
std::vector<std::filesystem::path> goldenTraceFolders();
// A folder's name as a test name: letters and digits, '_' for the rest.
std::string testNameOf(const std::filesystem::path &folder);

// Diagnostics as "LINE:COL: error: message" lines, for readable failures.
std::string describe(const lang::Diagnostics &diagnostics);

} // namespace yalta::test
