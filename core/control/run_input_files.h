#pragma once

#include "kb/world_file.h"
#include "script/environment_script.h"
#include "util/result.h"

#include <string>

namespace yalta::control {

// The files a run reads besides its plan (cli.md §2, control.md §1), for the studio's Run
// mode and Simulation view. A refusal is one line naming the file: what util/files says
// of a file it cannot read, "S:LINE:COL: error: ..." for a malformed script
// (util/located_error.h), "W: error: /json/pointer: reason" for a malformed world. (The
// CLI reads them in cli/cli_inputs, where an unreadable file also gets the program's name.)

Result<script::EnvironmentScript> readScriptFile(const std::string &path);
// An empty path is the embedded world.
Result<kb::WorldFile> readWorldFileOrEmbedded(const std::string &path);

} // namespace yalta::control
