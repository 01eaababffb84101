#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

namespace yalta::gen {

// What a generated case runs against.
enum class CaseKind {
    Scripted, // `run --no-world --script`: the script answers everything
    World,    // the embedded world (resources/default.world.json) and a script beside it
    Symbolic, // the embedded world, no primitive and no duration: run and simulate agree
};

const char *caseKindName(CaseKind kind);

// One generated plan and environment script, valid by construction (`check` accepts the
// plan), with what the oracles need to know of it.
struct GeneratedCase {
    std::uint64_t seed = 0;
    CaseKind kind = CaseKind::Scripted;
    std::string plan;
    std::string script;
    // Every instance path the run can name (composite bodies expanded), by class kind:
    // 'a' atomic, 'c' continuous, 'm' composite.
    std::map<std::string, char> kinds;
    // Scripted cases: each instance path's number of actual parameters, and the data
    // paths (`v1` for `*v1`) its actual parameters read.
    std::map<std::string, int> arity;
    std::map<std::string, std::set<std::string>> dataRefs;
};

// The case of a seed: mostly scripted plans, one seed in five against the embedded world,
// one in ten symbolic.
GeneratedCase generateCase(std::uint64_t seed);

GeneratedCase generateScripted(std::uint64_t seed);
GeneratedCase generateWorld(std::uint64_t seed);
GeneratedCase generateSymbolic(std::uint64_t seed);

} // namespace yalta::gen
