#pragma once

#include "expr/value.h"

#include <nlohmann/json.hpp>

namespace yalta::kb {

// A knowledge-base value in the world file: numbers, truth values, strings, and a vector as
// an array of three numbers; null for the null value.
nlohmann::json toJson(const expr::Value &value);

} // namespace yalta::kb
