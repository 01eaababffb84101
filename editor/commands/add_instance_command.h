#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Declares a plan-level action instance (after the others), as the palette does before
// it inserts an act naming it.
class AddInstanceCommand : public PlanCommand {
public:
    AddInstanceCommand(PlanDocument *document, lang::ActionDecl action);

    void redo() override;
    void undo() override;

private:
    lang::ActionDecl m_action;
};

} // namespace yalta::editor::commands
