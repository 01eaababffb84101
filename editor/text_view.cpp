#include "editor/text_view.h"

#include "editor/plan_document.h"

#include <QFontDatabase>
#include <QHelpEvent>
#include <QTextBlock>
#include <QToolTip>
#include <algorithm>

namespace yalta::editor {

namespace {

// A diagnostic points at the start of a token: underline up to its end, so that the
// mark is visible, and at least one character.
bool endsToken(QChar c) {
    return c.isSpace() || c == QLatin1Char('(') || c == QLatin1Char(')');
}

} // namespace

TextView::TextView(PlanDocument *document, QWidget *parent)
    : QPlainTextEdit(parent)
    , m_document(document) {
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
    setPlainText(QString::fromStdString(m_document->text()));
    m_reloading = false;
    m_edited = false;
    m_behind = false;
    showDiagnostics(m_document->diagnostics());
    if (wasEdited)
        emit editStateChanged();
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
}

QString TextView::diagnosticsAt(int position) const {
    QStringList messages;
    for (const Marker &marker : m_markers)
        if (marker.range.selectionStart() <= position && position < marker.range.selectionEnd())
            messages.append(marker.message);
    return messages.join(QLatin1Char('\n'));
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
        underline.format.setUnderlineColor(marker.error ? QColor(0xd0, 0x20, 0x20)
                                                        : QColor(0xd0, 0x90, 0x00));
        selections.append(underline);
    }
    setExtraSelections(selections);
}

} // namespace yalta::editor
