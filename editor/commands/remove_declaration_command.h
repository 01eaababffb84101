#pragma once

#include "editor/commands/declaration_ref.h"
#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Removes a declaration that nothing uses; one still in use makes no edit (canRemove()
// says by what). Undo puts it back at its place.
class RemoveDeclarationCommand : public PlanCommand {
public:
    RemoveDeclarationCommand(PlanDocument *document, DeclarationRef ref);

    void redo() override;
    void undo() override;

private:
    DeclarationRef m_ref;
    lang::Program m_removed; // the fragment taken out
    std::size_t m_index = 0;
};

} // namespace yalta::editor::commands
