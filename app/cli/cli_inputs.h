#pragma once

#include "kb/world_file.h"
#include "script/environment_script.h"

#include <optional>
#include <ostream>
#include <string>

namespace yalta::cli {

// The files `run` and `simulate` take besides the plan. Each prints why it cannot be
// read (positioned where the error has a place) and gives nothing; the caller exits 1.

// An environment script (cli.md §2).
std::optional<script::EnvironmentScript> readScriptOption(const std::string &path,
                                                          std::ostream &err);
// A world file (control.md §1); without a path, the embedded world.
std::optional<kb::WorldFile> readWorldOption(const std::optional<std::string> &path,
                                             std::ostream &err);

} // namespace yalta::cli
