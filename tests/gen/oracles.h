#pragma once

#include "generated_case.h"

#include <string>
#include <vector>

namespace yalta::gen {

// One oracle's verdict against a case: which oracle, and what it saw (for a trace, the
// first line that differs).
struct Fault {
    std::string oracle;
    std::string detail;
};

struct CaseOptions {
    bool resumeEveryStep = true; // the resume oracle at every step, or at three
    int mutations = 4;           // mutated texts fed to `check`
};

// What checking one case found, and what it took.
struct CaseReport {
    GeneratedCase generated;
    std::vector<Fault> faults;
    long long steps = 0;   // reactions of the uninterrupted run
    long long resumed = 0; // checkpoints written and resumed
    std::string outcome;   // of the uninterrupted run
};

// Runs every oracle on the case (oracles.cpp lists them); stops an oracle at its first
// fault, not the others.
CaseReport checkCase(const GeneratedCase &c, const CaseOptions &options = {});

// The plan, the script and every fault, ready to paste into a reproducer.
std::string reproducer(const CaseReport &report);

// The oracles by name, in the order they run, for the soak's counts.
const std::vector<std::string> &oracleNames();

} // namespace yalta::gen
