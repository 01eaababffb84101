#pragma once

#include "editor/commands/declaration_ref.h"
#include "editor/commands/plan_command.h"

namespace yalta::editor::commands {

// Replaces a declaration with another of the same kind and name, given as a fragment:
// a condition's expression, an event's description, a relation's arity, an instance's
// class and parameters, a class's clauses. A fragment with another name (renaming is
// RenameDeclarationCommand's) or a missing declaration makes no edit. A fragment that
// carries no comment keeps the old declaration's comments (declaration_comments.h); one
// that carries some has its own.
class ReplaceDeclarationCommand : public PlanCommand {
public:
    ReplaceDeclarationCommand(PlanDocument *document, DeclarationRef ref, lang::Program fragment);

    void redo() override;
    void undo() override;

private:
    void put(const lang::Program &fragment);

    DeclarationRef m_ref;
    lang::Program m_new;
    lang::Program m_old;
    std::size_t m_index = 0;
};

} // namespace yalta::editor::commands
