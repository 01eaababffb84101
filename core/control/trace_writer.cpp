#include "control/trace_writer.h"

namespace yalta::control {

namespace {

nlohmann::ordered_json valueJson(const exec::Value &value) {
    struct Visitor {
        nlohmann::ordered_json operator()(std::monostate) const { return nullptr; }
        nlohmann::ordered_json operator()(bool b) const { return b; }
        nlohmann::ordered_json operator()(double d) const {
            if (d == static_cast<double>(static_cast<long long>(d)) && d > -1e15 && d < 1e15)
                return static_cast<long long>(d);
            return d;
        }
        nlohmann::ordered_json operator()(const std::string &s) const { return s; }
        nlohmann::ordered_json operator()(const exec::Vec3 &v) const { return {v.x, v.y, v.z}; }
    };
    return std::visit(Visitor{}, value);
}

nlohmann::ordered_json timeJson(double t) {
    return valueJson(exec::Value{t});
}

} // namespace

nlohmann::ordered_json signalJson(const exec::Signal &s) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array({exec::signalName(s.kind), s.subject});
    switch (s.kind) {
    case exec::SignalKind::Qact:
    case exec::SignalKind::Qalarm:
    case exec::SignalKind::Ract:
    case exec::SignalKind::Rcond:
        j.push_back(s.word);
        break;
    case exec::SignalKind::Ralt:
        j.push_back(s.branch);
        break;
    case exec::SignalKind::Rval:
        j.push_back(valueJson(s.value));
        break;
    default:
        break;
    }
    if (s.params) {
        nlohmann::ordered_json params = nlohmann::ordered_json::object();
        for (const exec::Param &p : *s.params)
            params[p.name] = valueJson(p.value);
        j.push_back(params);
    }
    if (s.reason)
        j.push_back(*s.reason);
    return j;
}

void TraceWriter::line(const nlohmann::ordered_json &object) {
    m_out << object.dump() << '\n';
    m_out.flush();
}

void TraceWriter::reaction(long long step,
                           double time,
                           const std::vector<exec::Signal> &inputs,
                           const exec::Reaction &reaction) {
    nlohmann::ordered_json j;
    j["kind"] = "reaction";
    j["step"] = step;
    j["time"] = timeJson(time);
    auto list = [](const std::vector<exec::Signal> &signals) {
        nlohmann::ordered_json a = nlohmann::ordered_json::array();
        for (const exec::Signal &s : signals)
            a.push_back(signalJson(s));
        return a;
    };
    j["in"] = list(inputs);
    j["out"] = list(reaction.outputs);
    j["internal"] = list(reaction.internal);
    nlohmann::ordered_json ignored = nlohmann::ordered_json::array();
    for (const exec::IgnoredInput &i : reaction.ignored)
        ignored.push_back(
            nlohmann::ordered_json{{"signal", signalJson(i.signal)}, {"reason", i.reason}});
    j["ignored"] = ignored;
    m_out << j.dump() << '\n';
    m_out.flush();
}

void TraceWriter::end(const std::string &outcome,
                      long long step,
                      double time,
                      const std::vector<exec::Waiting> &waiting,
                      std::size_t undelivered) {
    nlohmann::ordered_json j;
    j["kind"] = "end";
    j["outcome"] = outcome;
    j["step"] = step;
    j["time"] = timeJson(time);
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (const exec::Waiting &x : waiting)
        w.push_back(nlohmann::ordered_json{
            {"node", x.node}, {"what", x.what}, {"name", x.name}, {"state", x.state}});
    j["waiting"] = w;
    j["undelivered"] = undelivered;
    m_out << j.dump() << '\n';
    m_out.flush();
}

} // namespace yalta::control
