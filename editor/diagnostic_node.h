#pragma once

#include "lang/program.h"

#include <string>

namespace yalta::editor {

// The stable id of the node of the main plan a diagnostic at pos belongs to: the node
// whose text holds that place, the innermost one (nodes keep only where they start, so
// it is the last node, in text order, that starts at or before pos). A place in the plan
// declaration before its first instruction belongs to the root seq; a place outside the
// plan declaration (a class, an instance, the checkpoint context) to no node: empty.
// Plain C++, no Qt.
std::string diagnosticNodeId(const lang::Program &program, const lang::SourcePos &pos);

} // namespace yalta::editor
