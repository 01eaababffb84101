#include "cli/cli_inputs.h"

#include "cli/cli_arguments.h"
#include "control/embedded_run.h"
#include "util/files.h"

namespace yalta::cli {

std::optional<script::EnvironmentScript> readScriptOption(const std::string &path,
                                                          std::ostream &err) {
    Result<std::string> text = readFile(path);
    if (!text) {
        err << "yalta: " << text.error() << "\n";
        return std::nullopt;
    }
    Result<script::EnvironmentScript> parsed = script::parseEnvironmentScript(text.value());
    if (!parsed) {
        printLocated(err, path, parsed.error());
        return std::nullopt;
    }
    return std::move(parsed).value();
}

std::optional<kb::WorldFile> readWorldOption(const std::optional<std::string> &path,
                                             std::ostream &err) {
    Result<std::string> text =
        path ? readFile(*path) : Result<std::string>::success(control::defaultWorldText());
    if (!text) {
        err << "yalta: " << text.error() << "\n";
        return std::nullopt;
    }
    Result<kb::WorldFile> world = kb::readWorldFile(text.value());
    if (!world) {
        err << path.value_or("the embedded world") << ": error: " << world.error() << "\n";
        return std::nullopt;
    }
    return std::move(world).value();
}

} // namespace yalta::cli
