#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Sets the class of an action instance of a scope (term_scope.h: the plan, or a composite
// class for its local instances); the act nodes naming it follow.
class SetInstanceClassCommand : public PlanCommand {
public:
    SetInstanceClassCommand(PlanDocument *document,
                            std::string instance,
                            std::string className,
                            std::string scope = {});

    void redo() override;
    void undo() override;

private:
    void setClass(const std::string &className);

    std::string m_instance;
    std::string m_className;
    std::string m_scope;
    std::string m_oldClassName;
};

} // namespace yalta::editor::commands
