#include "kb/json_value.h"

namespace yalta::kb {

nlohmann::json toJson(const expr::Value &value) {
    if (const bool *b = std::get_if<bool>(&value))
        return *b;
    if (const double *d = std::get_if<double>(&value))
        return *d;
    if (const std::string *s = std::get_if<std::string>(&value))
        return *s;
    if (const expr::Vec3 *v = std::get_if<expr::Vec3>(&value))
        return nlohmann::json::array({v->x, v->y, v->z});
    return nullptr;
}

} // namespace yalta::kb
