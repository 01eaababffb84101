#pragma once

#include <QUndoCommand>
#include <string>

namespace yalta::editor {
class PlanDocument;
}

namespace yalta::editor::commands {

// Replaces the document's whole text: applying the text view, recovering an autosave
// copy. It is the one command that holds texts instead of node ids, because what it
// changes is everything; undo brings the previous text (and so the previous program and
// its ids) back.
class ReplaceTextCommand : public QUndoCommand {
public:
    ReplaceTextCommand(PlanDocument *document, std::string text, const QString &label);

    void redo() override;
    void undo() override;

private:
    PlanDocument *m_document;
    std::string m_text;
    std::string m_oldText;
};

} // namespace yalta::editor::commands
