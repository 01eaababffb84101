#include "kb/json_value.h"
#include "kb/world_file.h"

namespace yalta::kb {

namespace {

nlohmann::json attributesJson(const Attributes &attributes) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto &[name, value] : attributes)
        out[name] = toJson(value);
    return out;
}

} // namespace

nlohmann::json worldJson(const KnowledgeBase &kb, const std::vector<FaultSpec> &faults) {
    nlohmann::json doc;
    doc["classes"] = nlohmann::json::object();
    for (const auto &[name, def] : kb.classes()) {
        nlohmann::json c = nlohmann::json::object();
        if (!def.parent.empty())
            c["parent"] = def.parent;
        if (!def.defaults.empty())
            c["attributes"] = attributesJson(def.defaults);
        doc["classes"][name] = c;
    }
    doc["objects"] = nlohmann::json::object();
    for (const std::string &name : kb.objectNames()) {
        const ObjectDef &object = *kb.findObject(name);
        nlohmann::json o = attributesJson(object.values);
        o["class"] = object.className;
        if (!object.contains.empty())
            o["contains"] = object.contains;
        doc["objects"][name] = o;
    }
    doc["facts"] = nlohmann::json::array();
    for (const auto &[key, fact] : kb.facts()) {
        nlohmann::json tuple = nlohmann::json::array({fact.relation});
        for (const expr::Value &arg : fact.args)
            tuple.push_back(toJson(arg));
        doc["facts"].push_back(tuple);
    }
    doc["variables"] = attributesJson(kb.variables());
    if (!faults.empty()) {
        doc["faults"] = nlohmann::json::array();
        for (const FaultSpec &f : faults) {
            nlohmann::json j = {
                {"at", f.at}, {"effector", f.effector}, {"kind", faultKindName(f.kind)}};
            if (f.kind == FaultKind::Blocked)
                j["for"] = f.duration;
            doc["faults"].push_back(j);
        }
    }
    return doc;
}

std::string writeWorldFile(const KnowledgeBase &kb, const std::vector<FaultSpec> &faults) {
    return worldJson(kb, faults).dump(2) + "\n";
}

} // namespace yalta::kb
