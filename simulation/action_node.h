#pragma once

#include "lang/program.h"

#include <optional>
#include <string>

namespace yalta::simulation {

// The node of the main plan that an action's instance path stands for in the diagram:
// the act node of its top-level instance (`chercher_male.aller_objet` is drawn inside
// `chercher_male`'s box). None when the plan has no such instance.
std::optional<std::string> actionNodeId(const lang::Program &program, const std::string &path);

} // namespace yalta::simulation
