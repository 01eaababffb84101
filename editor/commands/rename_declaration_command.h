#pragma once

#include "editor/commands/declaration_ref.h"
#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Renames a declaration and every use of it (the acts naming an instance, the guards
// naming a condition, the instances of a class, ...). A name that is taken, or already
// written somewhere, makes no edit (canRename() says why), so that undo, renaming back,
// restores exactly the text before.
class RenameDeclarationCommand : public PlanCommand {
public:
    RenameDeclarationCommand(PlanDocument *document, DeclarationRef ref, std::string name);

    void redo() override;
    void undo() override;

private:
    DeclarationRef m_ref;
    std::string m_name;
};

} // namespace yalta::editor::commands
