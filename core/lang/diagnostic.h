#pragma once

#include "lang/source_pos.h"

#include <string>
#include <string_view>
#include <vector>

namespace yalta::lang {

enum class Severity { Error, Warning };

// One finding of the reader, parser or checker, at a place in the text.
struct Diagnostic {
    Severity severity = Severity::Error;
    SourcePos pos;
    std::string message;
};

using Diagnostics = std::vector<Diagnostic>;

// "FILE:LINE:COL: error: MESSAGE", the form of language.md §5.
std::string formatDiagnostic(std::string_view file, const Diagnostic &diagnostic);

bool hasErrors(const Diagnostics &diagnostics);

// Orders diagnostics by place, keeping the order of those at one place (file order).
void sortByPlace(Diagnostics &diagnostics);

} // namespace yalta::lang
