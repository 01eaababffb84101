#include "editor/commands/replace_text_command.h"

#include "editor/plan_document.h"

namespace yalta::editor::commands {

ReplaceTextCommand::ReplaceTextCommand(PlanDocument *document,
                                       std::string text,
                                       const QString &label)
    : QUndoCommand(label)
    , m_document(document)
    , m_text(std::move(text))
    , m_oldText(document->text()) {}

void ReplaceTextCommand::redo() {
    m_document->replaceText(m_text);
}

void ReplaceTextCommand::undo() {
    m_document->replaceText(m_oldText);
}

} // namespace yalta::editor::commands
