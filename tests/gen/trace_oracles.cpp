#include "trace_oracles.h"

#include "control/json_signal.h"
#include "script/environment_script.h"

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace yalta::gen {

namespace {

using Json = nlohmann::ordered_json;

std::vector<Json> linesOf(const std::string &trace, std::string &error) {
    std::vector<Json> lines;
    std::istringstream in(trace);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        Json j = Json::parse(line, nullptr, false);
        if (j.is_discarded() || !j.is_object()) {
            error = "line " + std::to_string(n) + " is no JSON object: " + line;
            return {};
        }
        lines.push_back(std::move(j));
    }
    return lines;
}

bool isReaction(const Json &j) {
    return j.value("kind", "") == "reaction" && !j.contains("plan");
}

std::string where(std::size_t index, const Json &j) {
    return "line " + std::to_string(index + 1) + ": " + j.dump();
}

// The inputs of a reaction that were consumed: `in` less each ignored one (once each).
std::vector<Json> consumed(const Json &reaction) {
    std::vector<Json> in = reaction["in"].get<std::vector<Json>>();
    for (const Json &ignored : reaction["ignored"]) {
        for (auto it = in.begin(); it != in.end(); ++it)
            if (*it == ignored["signal"]) {
                in.erase(it);
                break;
            }
    }
    return in;
}

std::string text(const Json &signal, std::size_t i) {
    return signal.size() > i && signal[i].is_string() ? signal[i].get<std::string>() : "";
}

// Whether an input carries more arguments than its signal takes (semantics.md §2).
bool tooManyArguments(const Json &signal) {
    std::string name = text(signal, 0);
    if (name == "Ract") {
        std::string word = text(signal, 2);
        return signal.size() > (word == "nok" || word == "stop" ? 4u : 3u);
    }
    if (name == "Revent")
        return signal.size() > 2;
    return signal.size() > 3;
}

} // namespace

std::optional<std::string> checkTraceShape(const GeneratedCase &c, const std::string &trace) {
    std::string error;
    std::vector<Json> lines = linesOf(trace, error);
    if (!error.empty())
        return error;
    if (lines.empty() || lines.back().value("kind", "") != "end")
        return std::string("the trace does not end with an end line");
    static const std::set<std::string> kinds = {"reaction", "alarm",    "rule", "kb",
                                                "robot",    "operator", "end"};
    static const std::set<std::string> outputs = {"Qact", "Qalarm", "Qcond",   "Qevent",
                                                  "Qalt", "Qval",   "Qconfirm"};
    static const std::set<std::string> inputs = {"Ract", "Rcond", "Revent",
                                                 "Ralt", "Rval",  "Rconfirm"};
    long long lastStep = 0;
    double lastTime = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const Json &j = lines[i];
        std::string kind = j.value("kind", "");
        if (!kinds.count(kind))
            return "unknown kind: " + where(i, j);
        if (kind == "end" && i + 1 != lines.size())
            return "an end line before the last: " + where(i, j);
        if (!j.contains("time") || !j["time"].is_number())
            return "no time: " + where(i, j);
        if (kind != "reaction")
            continue;
        for (const char *key : {"step", "in", "out", "internal", "ignored"})
            if (!j.contains(key))
                return std::string("reaction without ") + key + ": " + where(i, j);
        if (j.contains("plan"))
            continue; // a backup plan's reaction: its own steps
        long long step = j["step"].get<long long>();
        double time = j["time"].get<double>();
        if (any && step != lastStep + 1)
            return "steps do not follow: " + where(i, j);
        if (any && time < lastTime)
            return "time goes back: " + where(i, j);
        if (!any && step < 1)
            return "steps count from 1: " + where(i, j);
        any = true;
        lastStep = step;
        lastTime = time;
        for (const char *key : {"in", "out", "internal"})
            for (const Json &s : j[key]) {
                const std::set<std::string> &names = std::string(key) == "out" ? outputs : inputs;
                if (!s.is_array() || s.empty() || !names.count(text(s, 0)))
                    return std::string("a signal in '") + key + "' that is none: " + where(i, j);
                if (!control::signalFromJson(s))
                    return "unreadable signal " + s.dump() + ": " + where(i, j);
            }
        for (const Json &ig : j["ignored"])
            if (!ig.contains("signal") || !ig.contains("reason") || !ig["reason"].is_string()
                || ig["reason"].get<std::string>().empty())
                return "an ignored input without its reason: " + where(i, j);
        if (consumed(j).size() + j["ignored"].size() != j["in"].size())
            return "an ignored input that did not come in: " + where(i, j);
    }
    const Json &end = lines.back();
    static const std::set<std::string> outcomes = {"completed", "stalled", "deadlock", "limit"};
    if (!outcomes.count(end.value("outcome", "")))
        return "unknown outcome: " + end.dump();
    for (const char *key : {"step", "waiting", "undelivered"})
        if (!end.contains(key))
            return std::string("end line without ") + key + ": " + end.dump();
    if (any && (end["step"].get<long long>() != lastStep || end["time"].get<double>() != lastTime))
        return "the end line's step or time is not the last reaction's: " + end.dump();
    static const std::set<std::string> whats = {"action", "condition", "event", "alt"};
    static const std::set<std::string> states = {"nil",  "delay", "await",  "armed",
                                                 "exec", "trap",  "values", "begin"};
    for (const Json &w : end["waiting"]) {
        if (!whats.count(w.value("what", "")) || !states.count(w.value("state", ""))
            || !w.contains("node") || !w.contains("name"))
            return "a waiting entry out of cli.md §3: " + w.dump();
    }
    // A node waiting for Rval answers is listed with "state": "values" (cli.md §3).
    std::map<std::string, long long> pendingReads;
    for (const Json &j : lines) {
        if (!isReaction(j))
            continue;
        for (const Json &s : j["out"])
            if (text(s, 0) == "Qval")
                ++pendingReads[text(s, 1)];
        for (const Json &s : consumed(j))
            if (text(s, 0) == "Rval")
                --pendingReads[text(s, 1)];
    }
    bool values = false;
    for (const Json &w : end["waiting"])
        values = values || w.value("state", "") == "values";
    for (const auto &[path, pending] : pendingReads)
        if (pending > 0 && !values && end.value("outcome", "") != "completed")
            return "Qval(" + path
                   + ") is unanswered and no waiting node is in state 'values': " + end.dump();
    if (c.kind != CaseKind::Scripted)
        return std::nullopt;
    // What the script scheduled: every `at` line's signals, and for each output the
    // signals of the first `on` line that matches it and is not used up.
    Result<script::EnvironmentScript> script = script::parseEnvironmentScript(c.script);
    if (!script)
        return "script: " + script.error();
    std::vector<int> uses(script.value().rules.size(), 0);
    long long scheduled = 0;
    long long delivered = 0;
    for (std::size_t r = 0; r < script.value().rules.size(); ++r)
        if (script.value().rules[r].isAt)
            scheduled += static_cast<long long>(script.value().rules[r].send.size());
    for (const Json &j : lines) {
        if (!isReaction(j))
            continue;
        delivered += static_cast<long long>(j["in"].size());
        for (const Json &s : j["out"]) {
            Result<exec::Signal> output = control::signalFromJson(s);
            for (std::size_t r = 0; output && r < script.value().rules.size(); ++r) {
                const script::ScriptRule &rule = script.value().rules[r];
                if (rule.isAt || (rule.times && uses[r] >= *rule.times)
                    || !script::matches(rule.pattern, output.value()))
                    continue;
                ++uses[r];
                scheduled += static_cast<long long>(rule.send.size());
                break;
            }
        }
    }
    long long undelivered = end["undelivered"].get<long long>();
    if (delivered + undelivered != scheduled)
        return "the script scheduled " + std::to_string(scheduled) + " inputs, the reactions took "
               + std::to_string(delivered) + " and the end line says " + std::to_string(undelivered)
               + " undelivered: " + end.dump();
    return std::nullopt;
}

std::map<std::string, std::string> checkProtocol(const GeneratedCase &c, const std::string &trace) {
    std::map<std::string, std::string> faults;
    auto report = [&faults](const std::string &oracle, const std::string &what) {
        faults.try_emplace("protocol:" + oracle, what);
    };
    std::string error;
    std::vector<Json> lines = linesOf(trace, error);
    if (!error.empty()) {
        report("trace", error);
        return faults;
    }
    auto kindOf = [&c](const std::string &a) {
        auto it = c.kinds.find(a);
        return it == c.kinds.end() ? '?' : it->second;
    };
    std::set<std::string> started;  // atomic actions running
    std::set<std::string> launched; // continuous actions launched and not yet ended
    // For data references read afresh (semantics.md §10): the index of each path's last
    // Qval among the outputs, and of each action's last signal carrying its parameters.
    std::map<std::string, long long> lastRead;
    std::map<std::string, long long> lastSignal;
    std::map<std::string, std::pair<long long, std::string>> lastWord; // step, word
    long long index = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const Json &j = lines[i];
        // Lateness counts only while the action runs (control.md §5).
        if (j.value("kind", "") == "alarm" && j.value("cause", "") == "late"
            && !started.count(j.value("action", "")))
            report("late", "a late alarm for " + j.value("action", "")
                               + ", which is not running: " + where(i, j));
        if (!isReaction(j))
            continue;
        for (const Json &s : j["in"]) {
            if (!tooManyArguments(s))
                continue;
            bool ignored = false;
            for (const Json &ig : j["ignored"])
                ignored = ignored || ig["signal"] == s;
            if (!ignored)
                report("arguments",
                       "an input with too many arguments was consumed (semantics.md §2): "
                           + where(i, j));
        }
        for (const Json &s : consumed(j)) {
            std::string word = text(s, 2);
            if (text(s, 0) == "Ract" && (word == "end" || word == "stop"))
                started.erase(text(s, 1));
            if (text(s, 0) == "Ract" && word == "stop")
                launched.erase(text(s, 1));
            // A continuous action terminated from its trap reduces as if launched: it enters
            // γ without a start signal (semantics.md §5, ActCont).
            if (text(s, 0) == "Ract" && word == "terminate" && kindOf(text(s, 1)) == 'c')
                launched.insert(text(s, 1));
        }
        long long step = j["step"].get<long long>();
        for (const Json &s : j["out"]) {
            ++index;
            std::string name = text(s, 0);
            std::string a = text(s, 1);
            std::string word = text(s, 2);
            if (name == "Qalarm" && text(s, 3).find("already running") != std::string::npos)
                report("already-running",
                       "a trap 'already running' (semantics.md §10, stop then redo): "
                           + where(i, j));
            if (name == "Qalarm" && (word == "interrupt" || word == "pre"))
                started.erase(a);
            if (name == "Qval")
                lastRead[a] = index;
            if (name != "Qact")
                continue;
            if (s.size() > 3 && s[3].is_object() && c.arity.count(a)
                && static_cast<int>(s[3].size()) != c.arity.at(a))
                report("params", "Qact(" + a + ", " + word + ") carries "
                                     + std::to_string(s[3].size()) + " parameters, its class takes "
                                     + std::to_string(c.arity.at(a))
                                     + " (semantics.md §10): " + where(i, j));
            if (s.size() > 3 && c.dataRefs.count(a)) {
                bool shared =
                    word == "effet" && lastWord[a] == std::make_pair(step, std::string("start"));
                for (const std::string &path : c.dataRefs.at(a)) {
                    auto read = lastRead.find(path);
                    auto last = lastSignal.find(a);
                    if (!shared
                        && (read == lastRead.end()
                            || (last != lastSignal.end() && read->second < last->second)))
                        report("fresh-read",
                               "Qact(" + a + ", " + word + ") without reading *" + path
                                   + " afresh since its last signal (semantics.md §10): "
                                   + where(i, j));
                }
                lastSignal[a] = index;
                lastWord[a] = {step, word};
            }
            if (word == "effet")
                started.erase(a);
            if ((word == "start" || word == "back") && kindOf(a) == 'a') {
                if (started.count(a))
                    report("start",
                           "Qact(" + a + ", " + word
                               + ") while it is already started and not ended, stopped or trapped: "
                               + where(i, j));
                started.insert(a);
            }
            if (word == "start" && kindOf(a) == 'c')
                launched.insert(a);
            if (word == "end") {
                if (!launched.count(a))
                    report("gamma",
                           "Qact(" + a
                               + ", end) for an action not launched, or a second one (γ is a "
                                 "set, semantics.md §10): "
                               + where(i, j));
                launched.erase(a);
            }
        }
    }
    const Json &end = lines.back();
    if (end.value("outcome", "") == "completed" && !launched.empty())
        report("gamma", "the plan completed and continuous action " + *launched.begin()
                            + " never got its Qact(a, end)");
    return faults;
}

std::vector<std::string> atomicStarts(const GeneratedCase &c, const std::string &trace) {
    std::string error;
    std::vector<std::string> out;
    for (const Json &j : linesOf(trace, error)) {
        if (!isReaction(j))
            continue;
        for (const Json &s : j["out"])
            if (text(s, 0) == "Qact" && text(s, 2) == "start" && c.kinds.count(text(s, 1))
                && c.kinds.at(text(s, 1)) == 'a')
                out.push_back(text(s, 1));
    }
    return out;
}

std::vector<long long> silentReactions(const std::string &trace) {
    std::string error;
    std::vector<long long> out;
    for (const Json &j : linesOf(trace, error)) {
        if (!isReaction(j))
            continue;
        if (!consumed(j).empty() && j["out"].empty() && j["internal"].empty())
            out.push_back(j["step"].get<long long>());
    }
    return out;
}

} // namespace yalta::gen
