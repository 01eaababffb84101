#include "sim/simulation_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace yalta::sim {

namespace {

using Json = nlohmann::ordered_json;

Json number(double d) {
    return std::isfinite(d) ? Json(d) : Json(nullptr); // JSON has no infinity
}

Json valueJson(const exec::Value &value) {
    struct Visitor {
        Json operator()(std::monostate) const { return nullptr; }
        Json operator()(bool b) const { return b; }
        Json operator()(double d) const { return number(d); }
        Json operator()(const std::string &s) const { return s; }
        Json operator()(const exec::Vec3 &v) const {
            return Json::array({number(v.x), number(v.y), number(v.z)});
        }
    };
    return std::visit(Visitor{}, value);
}

} // namespace

std::string simulationJson(const SimulationResult &result,
                           const std::map<std::string, long long> *witness) {
    Json doc;
    doc["completed"] = result.completed();
    Json actions = Json::array();
    for (const ActionInterval &a : result.actions)
        actions.push_back({{"name", a.name}, {"start", a.start}, {"end", a.end}});
    doc["actions"] = std::move(actions);
    Json facts = Json::array();
    for (const FactTimeline &f : result.facts) {
        Json fact = Json::array({f.fact.relation});
        for (const exec::Value &arg : f.fact.args)
            fact.push_back(valueJson(arg));
        Json spans = Json::array();
        for (const auto &[from, to] : f.spans)
            spans.push_back({from, to});
        facts.push_back({{"fact", std::move(fact)}, {"true", std::move(spans)}});
    }
    doc["facts"] = std::move(facts);
    Json failures = Json::array();
    for (const PreFailure &f : result.failures)
        failures.push_back({{"action", f.action}, {"time", f.time}, {"pre", f.pre}});
    doc["failures"] = std::move(failures);
    if (witness) {
        Json w = Json::object();
        for (const auto &[alt, branch] : *witness)
            w[alt] = branch;
        doc["witness"] = std::move(w);
    }
    return doc.dump(2) + "\n";
}

} // namespace yalta::sim
