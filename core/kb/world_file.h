#pragma once

#include "kb/fault_spec.h"
#include "kb/knowledge_base.h"
#include "util/result.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace yalta::kb {

// The content of a `*.world.json` file (control.md §1): the knowledge base it describes,
// with an empty history (the file is the initial state), and the faults to inject.
struct WorldFile {
    KnowledgeBase kb;
    std::vector<FaultSpec> faults;
    // Only in a checkpoint's world file (cli.md --checkpoint): what the simulated world
    // holds beside the KB (world::World::saveState), to restore it exactly.
    std::optional<nlohmann::json> worldState;
};

// Reads a world file's text. A malformed file is refused whole, with the JSON path of
// the first offence and the reason: "/objects/bras1/position/1: expected a number, found
// a string". Duplicate keys are refused too (JSON parsers would keep one silently).
Result<WorldFile> readWorldFile(const std::string &text);
// The same from parsed JSON (duplicate keys can no longer be seen).
Result<WorldFile> readWorldJson(const nlohmann::json &document);

// The world file of a knowledge base and its faults; reading it back gives the same content.
nlohmann::json worldJson(const KnowledgeBase &kb, const std::vector<FaultSpec> &faults);
std::string writeWorldFile(const KnowledgeBase &kb, const std::vector<FaultSpec> &faults);

} // namespace yalta::kb
