#pragma once

#include "kb/change.h"

namespace yalta::kb {

// Told of every change of a knowledge base after it is applied: the controller traces them,
// the inference engine marks the rules that read the changed value.
class KbObserver {
public:
    virtual ~KbObserver() = default;
    virtual void changed(const Change &change) = 0;
};

} // namespace yalta::kb
