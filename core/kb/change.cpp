#include "kb/change.h"

namespace yalta::kb {

const char *changeKindName(ChangeKind kind) {
    switch (kind) {
    case ChangeKind::DefineClass:
        return "define-class";
    case ChangeKind::DestroyClass:
        return "destroy-class";
    case ChangeKind::CreateObject:
        return "create";
    case ChangeKind::DestroyObject:
        return "destroy";
    case ChangeKind::SetValue:
        return "set";
    case ChangeKind::SetContainer:
        return "contain";
    case ChangeKind::AddFact:
        return "add";
    case ChangeKind::DelFact:
        return "del";
    }
    return "?";
}

} // namespace yalta::kb
