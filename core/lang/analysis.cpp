#include "lang/analysis.h"

#include "lang/checker.h"
#include "lang/parser.h"

namespace yalta::lang {

Analysis analyze(std::string_view text) {
    ParseResult parsed = parse(text);
    Analysis analysis;
    analysis.syntaxOk = !hasErrors(parsed.diagnostics);
    analysis.diagnostics = std::move(parsed.diagnostics);
    // language.md §5: a file with a syntax or lexical error gets only those diagnostics;
    // what would follow from the forms cut short (no plan, unknown names) is not reported.
    if (!parsed.refused && analysis.syntaxOk) {
        Diagnostics found = check(parsed.program);
        analysis.diagnostics.insert(analysis.diagnostics.end(), found.begin(), found.end());
    }
    sortByPlace(analysis.diagnostics);
    analysis.program = std::move(parsed.program);
    return analysis;
}

} // namespace yalta::lang
