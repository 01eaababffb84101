#pragma once

#include "control/scripted_run.h"
#include "generated_case.h"

#include <optional>
#include <string>

namespace yalta::gen {

// One run of a generated case through the library, in process: the plan (or a checkpoint)
// against its script alone, or against the embedded world (or a checkpoint's world file)
// with the script's lines first.
struct CaseRun {
    std::string trace;
    std::string checkpoint; // printed; empty when none was asked for or written
    std::string world;      // with the embedded world: the world file beside the checkpoint
    control::RunResult result;
    std::string error; // the plan, world or script could not be read: why
};

struct RunRequest {
    std::string plan;
    std::string script;
    bool world = false;
    std::string worldText; // empty: the embedded world
    std::optional<long long> stopAtStep;
    bool wantCheckpoint = false;
};

CaseRun runCase(const RunRequest &request);

// The request that runs a case from its start.
RunRequest requestFor(const GeneratedCase &c);

} // namespace yalta::gen
