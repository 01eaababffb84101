// libFuzzer target over running plans against the embedded world: any text that checks
// is run through the execution controller (knowledge base, inference engine, simulated
// robot) for a bounded number of steps and simulated seconds. Whatever the plan asks of
// the world (a primitive with arguments of the wrong type, a rule on a missing value),
// the run must end with an outcome: no crash, no hang, no undefined behaviour.

#include "control/embedded_run.h"
#include "lang/analysis.h"

#include <cstdint>
#include <memory>
#include <ostream>
#include <streambuf>
#include <string_view>

namespace {

class NullBuffer : public std::streambuf {
protected:
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char *, std::streamsize n) override { return n; }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    std::string_view text(reinterpret_cast<const char *>(data), size);
    yalta::lang::Analysis analysis = yalta::lang::analyze(text);
    if (analysis.program.isCheckpoint() || !analysis.program.plan
        || yalta::lang::hasErrors(analysis.diagnostics))
        return 0;
    auto world = yalta::kb::readWorldFile(yalta::control::defaultWorldText());
    if (!world)
        __builtin_trap(); // the embedded world must always read
    NullBuffer discard;
    std::ostream out(&discard);
    yalta::control::TraceWriter trace(out);
    yalta::control::RunLimits limits;
    limits.maxSteps = 300;
    limits.maxTime = 120.0;
    (void)yalta::control::runEmbedded(std::make_shared<yalta::lang::Program>(analysis.program),
                                      std::move(world).value(), nullptr, limits, trace);
    return 0;
}
