#include "lang/diagnostic.h"

#include <algorithm>

namespace yalta::lang {

std::string formatDiagnostic(std::string_view file, const Diagnostic &diagnostic) {
    std::string line(file);
    line += ':' + std::to_string(diagnostic.pos.line) + ':' + std::to_string(diagnostic.pos.column);
    line += diagnostic.severity == Severity::Error ? ": error: " : ": warning: ";
    line += diagnostic.message;
    return line;
}

bool hasErrors(const Diagnostics &diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic &d) { return d.severity == Severity::Error; });
}

void sortByPlace(Diagnostics &diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic &a, const Diagnostic &b) { return a.pos < b.pos; });
}

} // namespace yalta::lang
