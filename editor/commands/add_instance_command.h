#pragma once

#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Declares an action instance in a scope (term_scope.h: the plan, or a composite class for
// a local instance of its body), after the others, as the palette does before it inserts
// an act naming it.
class AddInstanceCommand : public PlanCommand {
public:
    AddInstanceCommand(PlanDocument *document, lang::ActionDecl action, std::string scope = {});

    void redo() override;
    void undo() override;

private:
    lang::ActionDecl m_action;
    std::string m_scope;
};

} // namespace yalta::editor::commands
