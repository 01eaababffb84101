#pragma once

#include "lang/program.h"

#include <string>

namespace yalta::editor {

// The id of the node a diagnostic at pos belongs to: the node whose text holds that
// place, the innermost one (nodes keep only where they start, so it is the last node, in
// text order, that starts at or before pos). A place in the plan declaration before its
// first instruction belongs to the root seq; a place in a composite class's body to a
// node of that body, as its tab names it ("CLASS:PATH", commands/node_path.h); a place
// elsewhere (a declaration, a class's other clauses, the checkpoint context) to no node:
// empty. Plain C++, no Qt.
std::string diagnosticNodeId(const lang::Program &program, const lang::SourcePos &pos);

} // namespace yalta::editor
