#pragma once

#include "expr/value.h"
#include "util/result.h"

#include <nlohmann/json.hpp>
#include <string>

namespace yalta::robot {

// The field at a dotted path of a topic's message ("pose.position"; "" is the message)
// as a KB value: a {x, y, z} object or an array of 3 numbers is a vector, a number, a
// boolean or a string is itself; anything else is an error saying why.
Result<expr::Value> topicField(const nlohmann::json &message, const std::string &field);

} // namespace yalta::robot
