#include "kb/fact.h"

#include "kb/json_value.h"

namespace yalta::kb {

std::string factKey(const Fact &fact) {
    nlohmann::json tuple = nlohmann::json::array({fact.relation});
    for (const expr::Value &arg : fact.args)
        tuple.push_back(toJson(arg));
    return tuple.dump();
}

std::string factText(const Fact &fact) {
    // Appended piece by piece: `"(" + string` trips GCC 12's -Wrestrict in Release builds.
    std::string text = "(";
    text += fact.relation;
    for (const expr::Value &arg : fact.args) {
        const std::string *s = std::get_if<std::string>(&arg);
        text += ' ';
        text += s ? nlohmann::json(*s).dump() : expr::valueText(arg);
    }
    text += ')';
    return text;
}

} // namespace yalta::kb
