#pragma once

#include "editor/commands/plan_command.h"
#include "util/result.h"

#include <vector>

namespace yalta::editor::commands {

// Sets the main plan's name and its parameters, `(params (P EXPR) ...)`: the plan's own
// declaration, its body being the term commands'. A name that is no declared-name symbol,
// or two parameters of one name, make no edit (check() says why); so does setting what
// is already there.
class SetPlanHeaderCommand : public PlanCommand {
public:
    SetPlanHeaderCommand(PlanDocument *document,
                         std::string name,
                         std::vector<lang::Binding> params);

    static Status check(const std::string &name, const std::vector<lang::Binding> &params);

    void redo() override;
    void undo() override;

private:
    void set(const std::string &name, const std::vector<lang::Binding> &params);

    std::string m_name;
    std::vector<lang::Binding> m_params;
    std::string m_oldName;
    std::vector<lang::Binding> m_oldParams;
};

} // namespace yalta::editor::commands
