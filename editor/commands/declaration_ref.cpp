#include "editor/commands/declaration_ref.h"

namespace yalta::editor::commands {

const char *declarationKeyword(DeclarationKind kind) {
    switch (kind) {
    case DeclarationKind::Relation:
        return "relation";
    case DeclarationKind::Event:
        return "event";
    case DeclarationKind::Condition:
        return "condition";
    case DeclarationKind::Class:
        return "class";
    case DeclarationKind::Instance:
        return "action";
    case DeclarationKind::Sync:
        return "sync";
    case DeclarationKind::Rule:
        return "rule";
    }
    return "";
}

} // namespace yalta::editor::commands
