#pragma once

#include "editor/commands/declaration_ref.h"
#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Declares a relation, event, condition, class or action instance (in the plan or in a
// composite class), after the others of its kind. The declaration comes as a fragment
// (declaration_table.h), as declaration_text.h reads it; one whose name is taken, or
// whose scope is no composite class, makes no edit (canAdd() says why).
class AddDeclarationCommand : public PlanCommand {
public:
    AddDeclarationCommand(PlanDocument *document,
                          DeclarationKind kind,
                          std::string scope,
                          lang::Program fragment);

    void redo() override;
    void undo() override;

private:
    DeclarationRef m_ref;
    lang::Program m_fragment;
    std::size_t m_index = 0;
};

} // namespace yalta::editor::commands
