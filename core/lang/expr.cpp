#include "lang/expr.h"

namespace yalta::lang {

const char *effectKeyword(EffectKind kind) {
    switch (kind) {
    case EffectKind::Add:
        return "add";
    case EffectKind::Del:
        return "del";
    case EffectKind::Set:
        return "set";
    case EffectKind::Alarm:
        return "alarm";
    case EffectKind::Stop:
        return "stop";
    case EffectKind::End:
        return "end";
    case EffectKind::Backup:
        return "backup";
    case EffectKind::Interrupt:
        return "interrupt";
    }
    return "?";
}

} // namespace yalta::lang
