// libFuzzer target over resuming checkpoints (semantics.md §8): any text that checks as a
// checkpoint is resumed, exactly and in recovery, run for a few reactions and written
// again. A context that does not fit its term must be a positioned error; nothing may
// crash, leak or hit undefined behaviour, and a written checkpoint must check.

#include "exec/interpreter.h"
#include "lang/analysis.h"
#include "lang/printer.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string_view>

namespace {

void exercise(const yalta::lang::Program &program, yalta::exec::ResumeMode mode) {
    auto shared = std::make_shared<yalta::lang::Program>(program);
    auto resumed = yalta::exec::Interpreter::resume(shared, mode);
    if (!resumed)
        return;
    yalta::exec::Interpreter &interpreter = *resumed.value();
    for (int i = 0; i < 3 && !interpreter.completed(); ++i)
        (void)interpreter.react({});
    std::string written = yalta::lang::print(interpreter.checkpoint());
    yalta::lang::Analysis again = yalta::lang::analyze(written);
    if (yalta::lang::hasErrors(again.diagnostics)) {
        std::fprintf(stderr, "a written checkpoint does not check:\n%s\n", written.c_str());
        std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char *>(data), size);
    yalta::lang::Analysis analysis = yalta::lang::analyze(text);
    if (!analysis.program.isCheckpoint() || yalta::lang::hasErrors(analysis.diagnostics))
        return 0;
    exercise(analysis.program, yalta::exec::ResumeMode::Exact);
    exercise(analysis.program, yalta::exec::ResumeMode::Recovery);
    return 0;
}
