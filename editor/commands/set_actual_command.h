#pragma once

#include "editor/commands/plan_command.h"

#include <optional>

namespace yalta::editor::commands {

// Sets an actual parameter of an action instance of a scope (term_scope.h) to an expression given
// as text, `(P EXPR)` (added after the others when the instance had none for P). Text that is no
// expression makes no edit.
class SetActualCommand : public PlanCommand {
public:
    SetActualCommand(PlanDocument *document,
                     std::string instance,
                     std::string param,
                     const std::string &expression,
                     std::string scope = {});

    void redo() override;
    void undo() override;

private:
    std::string m_instance;
    std::string m_param;
    std::string m_scope;
    std::optional<lang::Expr> m_value;
    std::optional<lang::Binding> m_old; // none: the instance had no such parameter
    std::size_t m_index = 0;
};

} // namespace yalta::editor::commands
