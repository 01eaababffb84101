#pragma once

#include "kb/knowledge_base.h"
#include "util/result.h"
#include "world/primitive_call.h"

#include <nlohmann/json.hpp>
#include <string>

namespace yalta::robot {

// A name with its {arg} placeholders replaced by the primitive's arguments, as text
// ("/{effector}/move_to" is "/bras1/move_to"); an unknown argument is an error.
Result<std::string> expandName(const std::string &pattern, const world::PrimitiveCall &call);

// A goal (or service request) built from a bridge template: {"param": ARG} is the
// primitive's argument, {"kb": PATH} the KB's value (its {arg} placeholders expanded), a
// vector as {x, y, z} ("as": "point", the default) or [x, y, z] ("as": "array"); anything
// else is copied as it is.
Result<nlohmann::json> buildGoal(const nlohmann::json &templ,
                                 const world::PrimitiveCall &call,
                                 const kb::KnowledgeBase &kb);

// A KB value as JSON, a vector as a point or an array.
nlohmann::json valueJson(const expr::Value &value, bool asArray);

} // namespace yalta::robot
