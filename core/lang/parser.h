#pragma once

#include "lang/diagnostic.h"
#include "lang/program.h"

#include <string_view>

namespace yalta::lang {

// The deepest list nesting a file may have (language.md §5); deeper is refused.
inline constexpr int kMaxNesting = 10000;

struct ParseResult {
    Program program;
    Diagnostics diagnostics; // lexical and syntactic errors, in file order
    // The file was refused as a whole (nesting too deep): the program is incomplete and
    // is not worth checking.
    bool refused = false;
};

// Reads a whole `.yalta` text into a Program. Never throws; every malformed part gives a
// positioned diagnostic and parsing goes on with the next form, so that one run reports
// every syntax error. Nested seqs are flattened (except in a checkpoint), single
// instructions standing for a branch are wrapped in a seq, and ids are assigned.
ParseResult parse(std::string_view text);

} // namespace yalta::lang
