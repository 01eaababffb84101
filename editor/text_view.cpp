#include "editor/text_view.h"

#include "editor/plan_document.h"

#include <QFontDatabase>
#include <QTextBlock>
#include <algorithm>

namespace yalta::editor {

TextView::TextView(PlanDocument *document, QWidget *parent)
    : QPlainTextEdit(parent)
    , m_document(document) {
    setObjectName(QStringLiteral("textView"));
    setReadOnly(true);
    // Read-only editors hide their cursor unless it can move by keyboard: keep it, it
    // shows where a diagnostic points.
    setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont font = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    font.setStyleHint(QFont::Monospace);
    setFont(font);
    setTabStopDistance(4 * fontMetrics().horizontalAdvance(QLatin1Char(' ')));
    setToolTip(tr("The plan in canonical form (the file's own text while it has syntax "
                  "errors)"));

    connect(m_document, &PlanDocument::changed, this, &TextView::reload);
    connect(this, &QPlainTextEdit::cursorPositionChanged, this, &TextView::highlightCurrentLine);
    reload();
}

void TextView::goToLine(int line, int column) {
    QTextBlock block = document()->findBlockByNumber(std::clamp(line, 1, blockCount()) - 1);
    // Columns count code points; the block's QString counts UTF-16 units.
    const QString blockText = block.text();
    int offset = 0;
    for (int codePoints = 1; codePoints < column && offset < blockText.size(); ++codePoints)
        offset += blockText.at(offset).isHighSurrogate() && offset + 1 < blockText.size() ? 2 : 1;

    QTextCursor cursor(block);
    cursor.setPosition(block.position() + offset);
    setTextCursor(cursor);
    centerCursor();
}

void TextView::reload() {
    setPlainText(QString::fromStdString(m_document->text()));
    highlightCurrentLine();
}

void TextView::highlightCurrentLine() {
    QTextEdit::ExtraSelection current;
    QColor color = palette().color(QPalette::Highlight);
    color.setAlpha(40);
    current.format.setBackground(color);
    current.format.setProperty(QTextFormat::FullWidthSelection, true);
    current.cursor = textCursor();
    current.cursor.clearSelection();
    setExtraSelections({current});
}

} // namespace yalta::editor
