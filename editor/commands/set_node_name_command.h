#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Sets the name a node carries: an act's action instance, a react's event, an alt's
// number, a par's sync graph (or `none`).
class SetNodeNameCommand : public PlanCommand {
public:
    SetNodeNameCommand(PlanDocument *document, std::string nodeId, std::string name);

    void redo() override;
    void undo() override;

private:
    void setName(const std::string &name);

    std::string m_nodeId;
    std::string m_name;
    std::string m_oldName;
};

} // namespace yalta::editor::commands
