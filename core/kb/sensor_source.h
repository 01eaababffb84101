#pragma once

#include "expr/value.h"

#include <optional>
#include <string>

namespace yalta::kb {

// Computes sensor values on read (`*bras1.min_clearance`, control.md §1): the simulated
// world installs one in the knowledge base; a bridge to a real robot would too.
class SensorSource {
public:
    virtual ~SensorSource() = default;
    // Whether object has a sensor named quantity: cheap, unlike reading it.
    virtual bool provides(const std::string &object, const std::string &quantity) const = 0;
    // The value of quantity for object, or nothing when this source has no such sensor.
    virtual std::optional<expr::Value> sense(const std::string &object,
                                             const std::string &quantity) const = 0;
};

} // namespace yalta::kb
