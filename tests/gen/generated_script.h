#pragma once

#include "gen_random.h"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace yalta::gen {

// What a scripted plan can ask at run time, composite bodies expanded.
struct ScriptFacts {
    const std::vector<std::string> &order;                // instance paths, term order
    const std::map<std::string, char> &kinds;             // path -> 'a', 'c', 'm'
    const std::vector<std::pair<std::string, int>> &alts; // name -> branches
    const std::set<std::string> &conditions;              // used by cond and tq
    const std::set<std::string> &events;                  // awaited by react
};

// A script that answers some questions in every way the spec allows (ok, nok then redo,
// back or terminate; end, stop then back, redo or terminate; branches, out of range
// first; loops that end) and leaves others unanswered; then inputs at fixed times that
// nothing may use, and the catch-all answers.
std::string scriptFor(const ScriptFacts &facts, Random &rng);

} // namespace yalta::gen
