#pragma once

#include "lang/diagnostic.h"
#include "lang/program.h"

#include <string_view>

namespace yalta::lang {

// A text parsed and checked: what `yalta check`, the editor and the loaders work from.
struct Analysis {
    Program program;
    Diagnostics diagnostics; // syntax and static-check findings together, in file order
    bool syntaxOk = true;    // no lexical or syntactic error: the program is complete
};

Analysis analyze(std::string_view text);

} // namespace yalta::lang
