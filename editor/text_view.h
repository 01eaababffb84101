#pragma once

#include <QPlainTextEdit>

namespace yalta::editor {

class PlanDocument;

// The plan as text, read-only for now, in a monospace font: the canonical text of the
// document's program when its syntax is OK, the file's raw text otherwise (both are
// PlanDocument::text()). It reloads whenever the document emits changed(); the document
// must outlive it. goToLine() places the cursor on a diagnostic's line and column.
class TextView : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit TextView(PlanDocument *document, QWidget *parent = nullptr);

    // Line and column are 1-based, the column counted in code points as in SourcePos;
    // both are clamped to the text.
    void goToLine(int line, int column = 1);

private:
    void reload();
    void highlightCurrentLine();

    PlanDocument *m_document;
};

} // namespace yalta::editor
