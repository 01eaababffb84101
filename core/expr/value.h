#pragma once

#include <string>
#include <variant>
#include <vector>

namespace yalta::expr {

struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    bool operator==(const Vec3 &) const = default;
};

// A run-time value: what an expression evaluates to and what signals carry. Null stands
// for a parameter whose evaluation failed (semantics.md §3.3: the query goes out with it).
using Value = std::variant<std::monostate, bool, double, std::string, Vec3>;

struct Param {
    std::string name;
    Value value;
    bool operator==(const Param &) const = default;
};
using Params = std::vector<Param>;

// The text of a value as a script literal compares it (cli.md §2: `7` matches 7 and "7"):
// numbers in their shortest form, strings as they are, true/false, null, (x y z).
std::string valueText(const Value &value);
// What a value is, for messages: "null", "a truth value", "a number", "a string", "a
// vector".
const char *typeName(const Value &value);
std::string numberText(double number);

} // namespace yalta::expr
