// libFuzzer target over the whole textual front end: reader, parser, checker, printer
// and the DOT writer. Beyond "no crash, no leak, no undefined behaviour", it checks the
// printer's two laws on every input that parses: fmt is idempotent and
// parse(fmt(x)) == parse(x).

#include "cli/dot_writer.h"
#include "lang/analysis.h"
#include "lang/parser.h"
#include "lang/printer.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

void fail(const char *law, const std::string &text) {
    std::fprintf(stderr, "printer law broken: %s\n--- printed:\n%s\n", law, text.c_str());
    std::abort();
}

int exercise(std::string_view text) {
    yalta::lang::Analysis analysis = yalta::lang::analyze(text);
    if (!analysis.syntaxOk)
        return 0;
    std::string once = yalta::lang::print(analysis.program);
    yalta::lang::ParseResult again = yalta::lang::parse(once);
    if (!again.diagnostics.empty())
        fail("the canonical text does not parse", once);
    if (!(again.program == analysis.program))
        fail("parse(fmt(x)) != parse(x)", once);
    if (yalta::lang::print(again.program) != once)
        fail("fmt(fmt(x)) != fmt(x)", once);
    if (analysis.program.plan)
        (void)yalta::lang::printNode(analysis.program.plan->body);
    if (!yalta::lang::hasErrors(analysis.diagnostics))
        (void)yalta::cli::writeSyncGraphsDot(analysis.program);
    return 0;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char *>(data), size);
    // Deep nesting needs a deep stack: run.sh raises the main thread's limit (the
    // programs use util/large_stack.h; a thread per input would slow fuzzing tenfold).
    return exercise(text);
}
