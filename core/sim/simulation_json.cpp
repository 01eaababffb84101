#include "sim/simulation_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace yalta::sim {

namespace {

using Json = nlohmann::ordered_json;

Json number(double d) {
    return std::isfinite(d) ? Json(d) : Json(nullptr); // JSON has no infinity
}

Json valueJson(const expr::Value &value) {
    struct Visitor {
        Json operator()(std::monostate) const { return nullptr; }
        Json operator()(bool b) const { return b; }
        Json operator()(double d) const { return number(d); }
        Json operator()(const std::string &s) const { return s; }
        Json operator()(const expr::Vec3 &v) const {
            return Json::array({number(v.x), number(v.y), number(v.z)});
        }
    };
    return std::visit(Visitor{}, value);
}

} // namespace

std::string simulationJson(const SimulationResult &result,
                           const std::map<std::string, long long> *witness) {
    // One record a line: readable, and still small for a plan of a thousand actions.
    auto list = [](const std::vector<Json> &items) {
        if (items.empty())
            return std::string("[]");
        std::string text = "[\n";
        for (std::size_t i = 0; i < items.size(); ++i)
            text += "    " + items[i].dump() + (i + 1 < items.size() ? ",\n" : "\n");
        return text + "  ]";
    };
    std::vector<Json> actions;
    for (const ActionInterval &a : result.actions)
        actions.push_back({{"name", a.name}, {"start", a.start}, {"end", a.end}});
    std::vector<Json> facts;
    for (const FactTimeline &f : result.facts) {
        Json fact = Json::array({f.fact.relation});
        for (const expr::Value &arg : f.fact.args)
            fact.push_back(valueJson(arg));
        Json spans = Json::array();
        for (const auto &[from, to] : f.spans)
            spans.push_back({from, to});
        facts.push_back({{"fact", std::move(fact)}, {"true", std::move(spans)}});
    }
    std::vector<Json> failures;
    for (const PreFailure &f : result.failures)
        failures.push_back({{"action", f.action}, {"time", f.time}, {"pre", f.pre}});
    std::string text =
        std::string("{\n  \"completed\": ") + (result.completed() ? "true" : "false");
    text += ",\n  \"actions\": " + list(actions);
    text += ",\n  \"facts\": " + list(facts);
    text += ",\n  \"failures\": " + list(failures);
    if (witness) {
        Json w = Json::object();
        for (const auto &[alt, branch] : *witness)
            w[alt] = branch;
        text += ",\n  \"witness\": " + w.dump();
    }
    return text + "\n}\n";
}

} // namespace yalta::sim
