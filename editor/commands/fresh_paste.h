#pragma once

#include "lang/program.h"

#include <string>
#include <vector>

namespace yalta::editor::commands {

// What pasting instructions into a scope's term (term_scope.h) adds to the plan so that
// it still checks (issue 18): each instance the term already uses gets a fresh name
// (`fl` → `fl_2`, the first number free), declared as a copy of the original's
// declaration; each sync graph a pasted par names and the term already uses is copied
// under a fresh name, its rules following the renamed instances; a pasted alternative
// whose number is taken gets the next free one. Names the scope does not declare are left
// as they are (the checker says so). Plain data, no Qt.
struct FreshPaste {
    std::vector<lang::Node> nodes;
    std::vector<lang::Program> instances; // fragments of one ActionDecl each, to add
    std::vector<lang::Program> syncs;     // fragments of one SyncDecl each, to add
};

FreshPaste
freshenPaste(const lang::Program &program, const std::string &scope, std::vector<lang::Node> nodes);

} // namespace yalta::editor::commands
