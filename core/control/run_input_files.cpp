#include "control/run_input_files.h"

#include "control/embedded_run.h"
#include "util/files.h"
#include "util/located_error.h"

namespace yalta::control {

Result<script::EnvironmentScript> readScriptFile(const std::string &path) {
    Result<std::string> text = readFile(path);
    if (!text)
        return Result<script::EnvironmentScript>::failure(text.error());
    Result<script::EnvironmentScript> parsed = script::parseEnvironmentScript(text.value());
    if (!parsed)
        return Result<script::EnvironmentScript>::failure(locatedError(path, parsed.error()));
    return parsed;
}

Result<kb::WorldFile> readWorldFileOrEmbedded(const std::string &path) {
    Result<std::string> text =
        path.empty() ? Result<std::string>::success(defaultWorldText()) : readFile(path);
    if (!text)
        return Result<kb::WorldFile>::failure(text.error());
    Result<kb::WorldFile> world = kb::readWorldFile(text.value());
    if (!world)
        return Result<kb::WorldFile>::failure(
            (path.empty() ? std::string("the embedded world") : path)
            + ": error: " + world.error());
    return world;
}

} // namespace yalta::control
