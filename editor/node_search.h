#pragma once

#include "lang/program.h"

#include <string>
#include <string_view>
#include <vector>

namespace yalta::editor {

// The nodes of the main plan that a search for `query` finds (case-insensitive, part of
// a word is enough): acts whose instance name, class or an actual parameter's text
// contains it, and reacts whose event does. Ids in preorder; none for an empty query.
std::vector<std::string> findNodes(const lang::Program &program, std::string_view query);

} // namespace yalta::editor
