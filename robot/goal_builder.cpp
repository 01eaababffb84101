#include "robot/goal_builder.h"

#include "kb/json_value.h"

namespace yalta::robot {

using nlohmann::json;

json valueJson(const expr::Value &value, bool asArray) {
    const expr::Vec3 *v = std::get_if<expr::Vec3>(&value);
    if (v && !asArray)
        return json{{"x", v->x}, {"y", v->y}, {"z", v->z}}; // a geometry_msgs Point
    return kb::toJson(value);                               // as the world files write values
}

Result<std::string> expandName(const std::string &pattern, const world::PrimitiveCall &call) {
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '{') {
            out += pattern[i];
            continue;
        }
        std::size_t close = pattern.find('}', i);
        if (close == std::string::npos)
            return Result<std::string>::failure("'" + pattern + "': a { without its }");
        std::string arg = pattern.substr(i + 1, close - i - 1);
        auto it = call.args.find(arg);
        if (it == call.args.end())
            return Result<std::string>::failure("'" + pattern + "': primitive " + call.primitive
                                                + " has no argument '" + arg + "'");
        out += expr::valueText(it->second);
        i = close;
    }
    return Result<std::string>::success(out);
}

Result<json>
buildGoal(const json &templ, const world::PrimitiveCall &call, const kb::KnowledgeBase &kb) {
    if (templ.is_array()) {
        json out = json::array();
        for (const json &item : templ) {
            Result<json> built = buildGoal(item, call, kb);
            if (!built)
                return built;
            out.push_back(std::move(built).value());
        }
        return Result<json>::success(std::move(out));
    }
    if (!templ.is_object())
        return Result<json>::success(templ);
    bool asArray = templ.value("as", "point") == "array";
    if (templ.contains("param")) {
        const std::string arg = templ["param"].get<std::string>();
        auto it = call.args.find(arg);
        if (it == call.args.end())
            return Result<json>::failure("primitive " + call.primitive + " has no argument '" + arg
                                         + "'");
        return Result<json>::success(valueJson(it->second, asArray));
    }
    if (templ.contains("kb")) {
        Result<std::string> path = expandName(templ["kb"].get<std::string>(), call);
        if (!path)
            return Result<json>::failure(path.error());
        std::optional<expr::Value> value = kb.read(path.value());
        if (!value)
            return Result<json>::failure("the knowledge base has no '" + path.value() + "'");
        return Result<json>::success(valueJson(*value, asArray));
    }
    json out = json::object();
    for (const auto &[key, item] : templ.items()) {
        Result<json> built = buildGoal(item, call, kb);
        if (!built)
            return built;
        out[key] = std::move(built).value();
    }
    return Result<json>::success(std::move(out));
}

} // namespace yalta::robot
