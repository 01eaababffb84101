#pragma once

#include "exec/signal.h"

namespace yalta::respond {

// Watches a PlanResponder: each query it answered with its reply, and each `effet` it
// applied. The studio or a test can record what the knowledge base told a run.
class ResponderObserver {
public:
    virtual ~ResponderObserver() = default;
    virtual void answered(const exec::Signal &query, const exec::Signal &reply) = 0;
    virtual void applied(const exec::Signal &effet) = 0;
};

} // namespace yalta::respond
