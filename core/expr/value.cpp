#include "expr/value.h"

#include <charconv>
#include <cmath>

namespace yalta::expr {

std::string numberText(double number) {
    if (std::isfinite(number) && number == std::floor(number) && std::fabs(number) < 1e15)
        return std::to_string(static_cast<long long>(number));
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
    return std::string(buffer, result.ptr);
}

std::string valueText(const Value &value) {
    struct Visitor {
        std::string operator()(std::monostate) const { return "null"; }
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(double d) const { return numberText(d); }
        std::string operator()(const std::string &s) const { return s; }
        std::string operator()(const Vec3 &v) const {
            // Appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "(" + string.
            std::string text = "(";
            text.append(numberText(v.x)).append(" ").append(numberText(v.y)).append(" ");
            return text.append(numberText(v.z)).append(")");
        }
    };
    return std::visit(Visitor{}, value);
}

const char *typeName(const Value &v) {
    switch (v.index()) {
    case 0:
        return "null";
    case 1:
        return "a truth value";
    case 2:
        return "a number";
    case 3:
        return "a string";
    default:
        return "a vector";
    }
}

} // namespace yalta::expr
