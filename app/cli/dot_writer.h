#pragma once

#include "lang/program.h"

#include <string>

namespace yalta::cli {

// Graphviz DOT of every par's synchronisation graph (the plan's and each composite
// class's), one cluster per par: sequence edges solid, `before` rules dashed, each
// `with` pair one undirected double line.
std::string writeSyncGraphsDot(const lang::Program &program);

} // namespace yalta::cli
