#include "test_support.h"

#include "lang/diagnostic.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace yalta::test {

std::string readText(const std::filesystem::path &path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::filesystem::path> filesIn(const std::filesystem::path &folder,
                                           const std::string &extension) {
    std::vector<std::filesystem::path> files;
    if (!std::filesystem::exists(folder))
        return files;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(folder))
        if (entry.is_regular_file() && entry.path().extension() == extension)
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::filesystem::path> allPlanFiles() {
    std::vector<std::filesystem::path> files = filesIn(sourceDir() / "plans", ".yalta");
    for (const auto &f : filesIn(sourceDir() / "tests" / "golden", ".yalta"))
        files.push_back(f);
    return files;
}

std::vector<std::filesystem::path> goldenTraceFolders() {
    std::vector<std::filesystem::path> folders;
    for (const auto &plan : filesIn(sourceDir() / "tests" / "golden" / "traces", ".yalta"))
        folders.push_back(plan.parent_path());
    return folders;
}

std::string testNameOf(const std::filesystem::path &folder) {
    std::string name = folder.filename().string();
    for (char &c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

std::string describe(const lang::Diagnostics &diagnostics) {
    std::string text;
    for (const lang::Diagnostic &d : diagnostics)
        text += lang::formatDiagnostic("", d) + "\n";
    return text;
}

} // namespace yalta::test
