#include "control/trace_replay.h"

#include "control/json_signal.h"
#include "control/json_text.h"
#include "exec/interpreter.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace yalta::control {

namespace {

using Json = nlohmann::ordered_json;

// Records what one reaction does to the nodes, against the statuses so far.
class ReplayRecorder : public exec::InterpreterObserver {
public:
    void begin(ReplayReaction *reaction) { m_reaction = reaction; }
    void statusChanged(const std::string &nodeId, exec::NodeStatus status) override {
        auto [it, fresh] = m_statuses.try_emplace(nodeId, exec::NodeStatus::Pending);
        m_reaction->statuses.push_back(StatusStep{nodeId, it->second, status});
        it->second = status;
        (void)fresh;
    }
    void loopIteration(const std::string &nodeId, int iteration) override {
        int &now = m_iterations[nodeId];
        m_reaction->iterations.push_back(IterationStep{nodeId, now, iteration});
        now = iteration;
    }

private:
    ReplayReaction *m_reaction = nullptr;
    std::map<std::string, exec::NodeStatus> m_statuses;
    std::map<std::string, int> m_iterations;
};

std::string jsonText(const exec::Signal &signal) {
    std::string out;
    appendJsonSignal(out, signal);
    return out;
}

Result<std::vector<exec::Signal>> signalsOf(const Json &line, const char *key) {
    using Made = Result<std::vector<exec::Signal>>;
    auto it = line.find(key);
    if (it == line.end() || !it->is_array())
        return Made::failure(std::string("a reaction needs an array \"") + key + "\"");
    std::vector<exec::Signal> signals;
    for (const Json &item : *it) {
        Result<exec::Signal> s = signalFromJson(item);
        if (!s)
            return Made::failure(std::string("\"") + key + "\": " + s.error());
        signals.push_back(std::move(s).value());
    }
    return Made::success(std::move(signals));
}

} // namespace

Result<TraceReplay> TraceReplay::load(std::shared_ptr<lang::Program> program,
                                      const std::string &text) {
    using Made = Result<TraceReplay>;
    TraceReplay replay;
    exec::Interpreter interpreter(std::move(program));
    ReplayRecorder recorder;
    Subscription recording = interpreter.observe(recorder);
    std::istringstream in(text);
    std::string raw;
    std::size_t lineNo = 0;
    bool ended = false;
    auto fail = [&lineNo](const std::string &why) {
        return Made::failure("line " + std::to_string(lineNo) + ": " + why);
    };
    while (std::getline(in, raw)) {
        ++lineNo;
        if (raw.find_first_not_of(" \t\r") == std::string::npos)
            continue;
        if (ended)
            return fail("the trace goes on after its \"end\" line");
        const Json line = Json::parse(raw, nullptr, false);
        if (line.is_discarded())
            return fail("not a JSON object");
        if (!line.is_object() || !line.contains("kind") || !line["kind"].is_string())
            return fail("a trace line is an object with a \"kind\"");
        const std::string kind = line["kind"].get<std::string>();
        if (kind == "end") {
            if (line.contains("outcome") && line["outcome"].is_string())
                replay.m_outcome = line["outcome"].get<std::string>();
            ended = true;
            continue;
        }
        if (kind != "reaction")
            continue; // the controller's events: the replay recomputes what they led to
        if (!line.contains("step") || !line["step"].is_number_integer() || !line.contains("time")
            || !line["time"].is_number())
            return fail("a reaction needs an integer \"step\" and a number \"time\"");
        const long long step = line["step"].get<long long>();
        if (step != interpreter.step() + 1)
            return fail("reaction " + std::to_string(step) + " where reaction "
                        + std::to_string(interpreter.step() + 1) + " was due");
        if (interpreter.completed())
            return fail("reaction " + std::to_string(step) + " after the plan completed");
        Result<std::vector<exec::Signal>> inputs = signalsOf(line, "in");
        if (!inputs)
            return fail(inputs.error());
        if (!line.contains("out") || !line["out"].is_array())
            return fail("a reaction needs an array \"out\"");
        ReplayReaction reaction;
        reaction.step = step;
        reaction.time = line["time"].get<double>();
        reaction.line = lineNo;
        for (const exec::Signal &s : inputs.value())
            reaction.inputs.push_back(exec::toText(s));
        recorder.begin(&reaction);
        const exec::Reaction out = interpreter.react(inputs.value());
        const Json &recorded = line["out"];
        for (std::size_t i = 0; i < std::max(out.outputs.size(), recorded.size()); ++i) {
            const std::string mine =
                i < out.outputs.size() ? jsonText(out.outputs[i]) : std::string("nothing");
            if (i < out.outputs.size() && i < recorded.size()
                && Json::parse(mine, nullptr, false) == recorded[i])
                continue;
            return fail("not a trace of this plan: output " + std::to_string(i + 1) + " is "
                        + (i < recorded.size() ? recorded[i].dump() : std::string("missing"))
                        + " in the trace, " + mine + " in the plan");
        }
        for (const exec::Signal &s : out.outputs)
            reaction.outputs.push_back(exec::toText(s));
        replay.m_reactions.push_back(std::move(reaction));
    }
    if (replay.m_reactions.empty())
        return Made::failure("line " + std::to_string(lineNo) + ": the trace has no reaction");
    return Made::success(std::move(replay));
}

} // namespace yalta::control
