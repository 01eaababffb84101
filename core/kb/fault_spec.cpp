#include "kb/fault_spec.h"

namespace yalta::kb {

const char *faultKindName(FaultKind kind) {
    return kind == FaultKind::Blocked ? "blocked" : "slip";
}

} // namespace yalta::kb
