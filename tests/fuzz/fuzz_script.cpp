// libFuzzer target over environment scripts (cli.md §2): the parser, and every parsed
// rule matched against and instantiated for a few outputs, must never crash, hang or
// misbehave under ASan/UBSan, whatever the text.

#include "script/environment_script.h"
#include "script/scripted_environment.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    std::string text(reinterpret_cast<const char *>(data), size);
    yalta::Result<yalta::script::EnvironmentScript> script =
        yalta::script::parseEnvironmentScript(text);
    if (!script)
        return 0;
    std::vector<yalta::exec::Signal> outputs{
        yalta::exec::Signal::qact("a", "pre", yalta::expr::Params{{"who", std::string("bras1")}}),
        yalta::exec::Signal::qact("cm.go", "start", yalta::expr::Params{}),
        yalta::exec::Signal::qact("a", "end")};
    yalta::exec::Signal alt;
    alt.kind = yalta::exec::SignalKind::Qalt;
    alt.subject = "7";
    outputs.push_back(alt);
    yalta::script::ScriptedEnvironment environment(script.value());
    (void)environment.respond(outputs, 0.0);
    while (std::optional<double> next = environment.nextTime())
        (void)environment.takeDue(*next);
    return 0;
}
