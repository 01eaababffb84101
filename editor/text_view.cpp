#include "editor/text_view.h"

#include "editor/line_margin.h"
#include "editor/plan_document.h"

#include <QFontDatabase>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QPainter>
#include <QScrollBar>
#include <QTextBlock>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace yalta::editor {

namespace {

// A diagnostic points at the start of a token: underline up to its end, so that the
// mark is visible, and at least one character.
bool endsToken(QChar c) {
    return c.isSpace() || c == QLatin1Char('(') || c == QLatin1Char(')');
}

// One colour per severity, for the underlines and the margin's markers alike.
QColor markerColor(bool error) {
    return error ? QColor(0xd0, 0x20, 0x20) : QColor(0xd0, 0x90, 0x00);
}

} // namespace

TextView::TextView(PlanDocument *document, QWidget *parent)
    : QPlainTextEdit(parent)
    , m_document(document)
    , m_margin(new LineMargin(this)) {
    setObjectName(QStringLiteral("textView"));
    setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont font = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    font.setStyleHint(QFont::Monospace);
    setFont(font);
    setTabStopDistance(4 * fontMetrics().horizontalAdvance(QLatin1Char(' ')));
    setToolTip(tr("The plan in canonical form: edit it and apply it (Ctrl+Return)"));

    connect(m_document, &PlanDocument::changed, this, &TextView::documentChanged);
    connect(this, &QPlainTextEdit::textChanged, this, &TextView::textEdited);
    connect(this, &QPlainTextEdit::cursorPositionChanged, this, &TextView::updateSelections);
    connect(this, &QPlainTextEdit::blockCountChanged, this, &TextView::updateMarginWidth);
    connect(this, &QPlainTextEdit::updateRequest, this, &TextView::updateMargin);
    updateMarginWidth();
    reload();
}

int TextView::positionOf(int line, int column) const {
    QTextBlock block = document()->findBlockByNumber(std::clamp(line, 1, blockCount()) - 1);
    // Columns count code points; the block's QString counts UTF-16 units.
    const QString blockText = block.text();
    int offset = 0;
    for (int codePoints = 1; codePoints < column && offset < blockText.size(); ++codePoints)
        offset += blockText.at(offset).isHighSurrogate() && offset + 1 < blockText.size() ? 2 : 1;
    return block.position() + offset;
}

void TextView::goToLine(int line, int column) {
    QTextCursor cursor(document());
    cursor.setPosition(positionOf(line, column));
    setTextCursor(cursor);
    centerCursor();
}

void TextView::revert() {
    reload();
}

void TextView::documentChanged() {
    if (!m_edited) {
        reload();
        return;
    }
    if (!m_behind) {
        m_behind = true;
        emit editStateChanged();
    }
}

void TextView::reload() {
    const bool wasEdited = m_edited || m_behind;
    m_reloading = true;
    showText(QString::fromStdString(m_document->text()));
    m_reloading = false;
    m_edited = false;
    m_behind = false;
    showDiagnostics(m_document->diagnostics());
    if (wasEdited)
        emit editStateChanged();
}

void TextView::showText(const QString &text) {
    const QString shown = toPlainText();
    if (shown == text)
        return;
    const qsizetype shorter = std::min(shown.size(), text.size());
    qsizetype prefix = 0;
    while (prefix < shorter && shown[prefix] == text[prefix])
        ++prefix;
    qsizetype suffix = 0;
    while (suffix < shorter - prefix
           && shown[shown.size() - 1 - suffix] == text[text.size() - 1 - suffix])
        ++suffix;
    // Never cut a surrogate pair in two.
    if (prefix > 0 && shown[prefix - 1].isHighSurrogate())
        --prefix;
    if (suffix > 0 && shown[shown.size() - suffix].isLowSurrogate())
        --suffix;
    if (shown.isEmpty() || prefix + suffix < shown.size() / 2) {
        setPlainText(text); // mostly new: faster whole, and nothing to keep
        return;
    }
    const int vertical = verticalScrollBar()->value();
    const int horizontal = horizontalScrollBar()->value();
    // The document's text is not the view's to undo: as setPlainText does, the change
    // leaves no undo step (setUndoRedoEnabled(false) clears the history).
    document()->setUndoRedoEnabled(false);
    QTextCursor cursor(document());
    cursor.setPosition(static_cast<int>(prefix));
    cursor.setPosition(static_cast<int>(shown.size() - suffix), QTextCursor::KeepAnchor);
    cursor.insertText(text.mid(prefix, text.size() - prefix - suffix));
    document()->setUndoRedoEnabled(true);
    verticalScrollBar()->setValue(vertical);
    horizontalScrollBar()->setValue(horizontal);
}

void TextView::textEdited() {
    if (m_reloading || m_edited)
        return;
    m_edited = true;
    emit editStateChanged();
}

void TextView::showDiagnostics(const lang::Diagnostics &diagnostics) {
    m_markers.clear();
    for (const lang::Diagnostic &diagnostic : diagnostics) {
        if (!diagnostic.pos.known())
            continue;
        const int start = positionOf(diagnostic.pos.line, diagnostic.pos.column);
        const QTextBlock block = document()->findBlock(start);
        const QString line = block.text();
        int end = start - block.position();
        while (end < line.size() && !endsToken(line.at(end)))
            ++end;
        QTextCursor range(document());
        range.setPosition(start);
        range.setPosition(std::max(block.position() + end, start + 1), QTextCursor::KeepAnchor);
        const bool error = diagnostic.severity == lang::Severity::Error;
        m_markers.push_back({range, error,
                             (error ? tr("error: %1") : tr("warning: %1"))
                                 .arg(QString::fromStdString(diagnostic.message))});
    }
    updateSelections();
    m_margin->update();
}

QString TextView::diagnosticsAt(int position) const {
    QStringList messages;
    for (const Marker &marker : m_markers)
        if (marker.range.selectionStart() <= position && position < marker.range.selectionEnd())
            messages.append(marker.message);
    return messages.join(QLatin1Char('\n'));
}

bool TextView::event(QEvent *event) {
    // Undo and Redo are the document's (Edit ▸ Undo/Redo) whatever has the focus; the
    // view's own undo is for text typed and not yet applied (issue 18).
    if (event->type() == QEvent::ShortcutOverride && !m_edited) {
        const auto *key = static_cast<QKeyEvent *>(event);
        if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo)) {
            event->ignore();
            return true;
        }
    }
    return QPlainTextEdit::event(event);
}

bool TextView::viewportEvent(QEvent *event) {
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        const QString text = diagnosticsAt(cursorForPosition(help->pos()).position());
        if (!text.isEmpty()) {
            QToolTip::showText(help->globalPos(), text, viewport());
            return true;
        }
    }
    return QPlainTextEdit::viewportEvent(event);
}

// The current line's band, then the diagnostics' underlines (they stay in place while the
// user types: the cursors of the extra selections follow the edits).
void TextView::updateSelections() {
    QList<QTextEdit::ExtraSelection> selections;
    QTextEdit::ExtraSelection current;
    QColor band = palette().color(QPalette::Highlight);
    band.setAlpha(40);
    current.format.setBackground(band);
    current.format.setProperty(QTextFormat::FullWidthSelection, true);
    current.cursor = textCursor();
    current.cursor.clearSelection();
    selections.append(current);
    for (const Marker &marker : m_markers) {
        QTextEdit::ExtraSelection underline;
        underline.cursor = marker.range;
        underline.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        underline.format.setUnderlineColor(markerColor(marker.error));
        selections.append(underline);
    }
    setExtraSelections(selections);
}

std::map<int, TextView::LineMarks> TextView::marksByLine() const {
    std::map<int, LineMarks> marks;
    for (const Marker &marker : m_markers) {
        LineMarks &line =
            marks[document()->findBlock(marker.range.selectionStart()).blockNumber() + 1];
        line.error = line.error || marker.error;
        line.messages.append(marker.message);
    }
    return marks;
}

std::vector<int> TextView::markedLines() const {
    std::vector<int> lines;
    for (const auto &[line, marks] : marksByLine())
        lines.push_back(line);
    return lines;
}

QString TextView::diagnosticsOnLine(int line) const {
    const std::map<int, LineMarks> marks = marksByLine();
    const auto found = marks.find(line);
    return found == marks.end() ? QString() : found->second.messages.join(QLatin1Char('\n'));
}

QSize TextView::sizeHint() const {
    const QSize base = QPlainTextEdit::sizeHint();
    const int documentMargin = static_cast<int>(std::ceil(document()->documentMargin()));
    // A column more than asked: the frame and the cursor take a few pixels of their own.
    const int width = (kColumns + 1) * fontMetrics().averageCharWidth() + 2 * documentMargin
                      + marginWidth() + 2 * frameWidth() + verticalScrollBar()->sizeHint().width();
    return {std::max(base.width(), width), base.height()};
}

// A marker's column as wide as a line is high, then the digits of the last line's number,
// then a gap before the text.
int TextView::marginWidth() const {
    const int digits = static_cast<int>(QString::number(std::max(1, blockCount())).size());
    return fontMetrics().height() + digits * fontMetrics().horizontalAdvance(QLatin1Char('9')) + 6;
}

int TextView::lineAt(int y) const {
    QTextBlock block = firstVisibleBlock();
    qreal top = blockBoundingGeometry(block).translated(contentOffset()).top();
    while (block.isValid() && top <= y) {
        const qreal bottom = top + blockBoundingRect(block).height();
        if (y < bottom)
            return block.blockNumber() + 1;
        block = block.next();
        top = bottom;
    }
    return 0;
}

void TextView::paintMargin(QPainter &painter, const QRect &rect) const {
    painter.fillRect(rect, palette().color(QPalette::Window));
    painter.setRenderHint(QPainter::Antialiasing);
    const std::map<int, LineMarks> marks = marksByLine();
    const int lineHeight = fontMetrics().height();
    const qreal disc = lineHeight * 0.6;
    const int numbersLeft = lineHeight;
    const int numbersWidth = m_margin->width() - numbersLeft - 4;
    QTextBlock block = firstVisibleBlock();
    qreal top = blockBoundingGeometry(block).translated(contentOffset()).top();
    while (block.isValid() && top <= rect.bottom()) {
        const qreal height = blockBoundingRect(block).height();
        if (block.isVisible() && top + height >= rect.top()) {
            const int line = block.blockNumber() + 1;
            painter.setPen(palette().color(QPalette::PlaceholderText));
            painter.drawText(QRectF(numbersLeft, top, numbersWidth, lineHeight),
                             Qt::AlignRight | Qt::AlignVCenter, QString::number(line));
            if (const auto found = marks.find(line); found != marks.end()) {
                painter.setPen(Qt::NoPen);
                painter.setBrush(markerColor(found->second.error));
                painter.drawEllipse(
                    QRectF((lineHeight - disc) / 2, top + (lineHeight - disc) / 2, disc, disc));
            }
        }
        block = block.next();
        top += height;
    }
}

void TextView::resizeEvent(QResizeEvent *event) {
    QPlainTextEdit::resizeEvent(event);
    placeMargin();
}

// The viewport leaves room on its left for the margin, which stands there, as high.
void TextView::updateMarginWidth() {
    setViewportMargins(marginWidth(), 0, 0, 0);
    placeMargin();
}

void TextView::placeMargin() {
    const QRect contents = contentsRect();
    m_margin->setGeometry(contents.left(), contents.top(), marginWidth(), contents.height());
}

// The viewport scrolled by dy, or its rect needs repainting: the margin follows.
void TextView::updateMargin(const QRect &rect, int dy) {
    if (dy != 0)
        m_margin->scroll(0, dy);
    else
        m_margin->update(0, rect.y(), m_margin->width(), rect.height());
}

} // namespace yalta::editor
