#pragma once

#include "lang/program.h"

#include <string>
#include <string_view>
#include <vector>

namespace yalta::editor {

// The nodes of a term that a search for `query` finds (case-insensitive, part of a word
// is enough): acts whose instance name, class or an actual parameter's text contains it,
// and reacts whose event does. The term is the scope's (commands/term_scope.h: the main
// plan, or a composite class's body, its acts naming the class's own instances). Ids in
// preorder, as the scope's diagram names them; none for an empty query.
std::vector<std::string>
findNodes(const lang::Program &program, std::string_view query, const std::string &scope = {});

} // namespace yalta::editor
