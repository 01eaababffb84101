#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Sets the condition guarding a cond's branch, or a tq's loop condition (index 0); `T`
// is the otherwise branch.
class SetGuardCommand : public PlanCommand {
public:
    SetGuardCommand(PlanDocument *document,
                    std::string nodeId,
                    std::size_t index,
                    std::string condition);

    void redo() override;
    void undo() override;

private:
    void setCondition(const std::string &condition);

    std::string m_nodeId;
    std::size_t m_index;
    std::string m_condition;
    std::string m_oldCondition;
};

} // namespace yalta::editor::commands
