#include "lang/analysis.h"

#include "lang/checker.h"
#include "lang/parser.h"

namespace yalta::lang {

Analysis analyze(std::string_view text) {
    ParseResult parsed = parse(text);
    Analysis analysis;
    analysis.syntaxOk = !hasErrors(parsed.diagnostics);
    analysis.diagnostics = std::move(parsed.diagnostics);
    if (!parsed.refused) {
        Diagnostics found = check(parsed.program, {analysis.syntaxOk});
        analysis.diagnostics.insert(analysis.diagnostics.end(), found.begin(), found.end());
    }
    sortByPlace(analysis.diagnostics);
    analysis.program = std::move(parsed.program);
    return analysis;
}

} // namespace yalta::lang
