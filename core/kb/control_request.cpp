#include "kb/control_request.h"

namespace yalta::kb {

const char *requestKindName(RequestKind kind) {
    switch (kind) {
    case RequestKind::Alarm:
        return "alarm";
    case RequestKind::Stop:
        return "stop";
    case RequestKind::End:
        return "end";
    case RequestKind::Backup:
        return "backup";
    case RequestKind::Interrupt:
        return "interrupt";
    }
    return "?";
}

} // namespace yalta::kb
