#include "robot/topic_field.h"

namespace yalta::robot {

using nlohmann::json;

Result<expr::Value> topicField(const json &message, const std::string &field) {
    const json *node = &message;
    std::size_t from = 0;
    while (!field.empty() && from <= field.size()) {
        std::size_t dot = field.find('.', from);
        std::string key = field.substr(from, dot == std::string::npos ? dot : dot - from);
        if (!node->is_object() || !node->contains(key))
            return Result<expr::Value>::failure("the message has no field '" + field + "'");
        node = &(*node)[key];
        if (dot == std::string::npos)
            break;
        from = dot + 1;
    }
    auto number = [](const json &n) {
        return n.is_number() ? n.get<double>() : 0.0;
    };
    if (node->is_object() && node->contains("x") && node->contains("y") && node->contains("z")
        && (*node)["x"].is_number() && (*node)["y"].is_number() && (*node)["z"].is_number())
        return Result<expr::Value>::success(
            expr::Vec3{number((*node)["x"]), number((*node)["y"]), number((*node)["z"])});
    if (node->is_array() && node->size() == 3 && (*node)[0].is_number() && (*node)[1].is_number()
        && (*node)[2].is_number())
        return Result<expr::Value>::success(
            expr::Vec3{number((*node)[0]), number((*node)[1]), number((*node)[2])});
    if (node->is_boolean())
        return Result<expr::Value>::success(node->get<bool>());
    if (node->is_number())
        return Result<expr::Value>::success(node->get<double>());
    if (node->is_string())
        return Result<expr::Value>::success(node->get<std::string>());
    return Result<expr::Value>::failure("the field '" + field
                                        + "' is no vector, number, boolean or string");
}

} // namespace yalta::robot
