#pragma once

#include <string>

namespace yalta::kb {

enum class FaultKind {
    Blocked, // the effector does not move for `duration` seconds
    Slip,    // the object the effector holds drops where it is
};

// A fault to inject into the simulated world at a simulated time (control.md §3), as the
// world file lists it: {"at": 2.0, "effector": "bras1", "kind": "blocked", "for": 1.5}.
struct FaultSpec {
    double at = 0.0;
    std::string effector;
    FaultKind kind = FaultKind::Blocked;
    double duration = 0.0; // `for`: Blocked only

    bool operator==(const FaultSpec &) const = default;
};

const char *faultKindName(FaultKind kind);

} // namespace yalta::kb
