#pragma once

#include "lang/diagnostic.h"

#include <QPlainTextEdit>
#include <QStringList>
#include <QTextCursor>
#include <map>
#include <vector>

class QPainter;

namespace yalta::editor {

class LineMargin;
class PlanDocument;

// The plan as text, editable, in a monospace font: the canonical text of the document's
// program when its syntax is OK, the file's raw text otherwise (both are
// PlanDocument::text()). It follows the document whenever that emits changed(), unless
// it holds edits the user has not applied yet: then it keeps them and reports that the
// document moved on (isBehind()), and the text pane lets the user apply or revert. Each
// diagnostic shown (the document's, or those of a text that failed to apply) is a wavy
// underline at its line and column with its message as tooltip, and a marker in the left
// margin (LineMargin), which also numbers the lines. The document must outlive it.
class TextView : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit TextView(PlanDocument *document, QWidget *parent = nullptr);

    // Line and column are 1-based, the column counted in code points as in SourcePos;
    // both are clamped to the text.
    void goToLine(int line, int column = 1);
    // The position in the text of that line and column, clamped the same way.
    int positionOf(int line, int column) const;

    // The user typed since the text was last loaded from the document.
    bool hasUnappliedEdits() const { return m_edited; }
    // The document changed while those edits were pending: the text no longer shows it.
    bool isBehind() const { return m_behind; }
    // Drops the unapplied edits and shows the document's text again.
    void revert();

    // Underlines these diagnostics, whose places are in the text shown.
    void showDiagnostics(const lang::Diagnostics &diagnostics);
    // The messages of the diagnostics underlined at a text position, one a line; empty
    // when there are none.
    QString diagnosticsAt(int position) const;

    // The margin's view of the diagnostics, by 1-based line (a diagnostic stays on its
    // line while the user types above it): the lines that carry one, in order, and the
    // messages on one line, one a line (empty when there are none).
    std::vector<int> markedLines() const;
    QString diagnosticsOnLine(int line) const;

    // Wide enough for kColumns columns of text beside the margin (issue 18): the main
    // window's splitter gives the text view its size hint.
    static constexpr int kColumns = 60;
    QSize sizeHint() const override;

    LineMargin *margin() const { return m_margin; }
    // Wide enough for the markers and the last line's number: it grows with the text.
    int marginWidth() const;
    // The 1-based line shown at height y of the viewport (and of the margin), or 0.
    int lineAt(int y) const;
    // Paints the margin's rect: its background, the visible lines' numbers and markers.
    void paintMargin(QPainter &painter, const QRect &rect) const;

signals:
    // hasUnappliedEdits() or isBehind() changed.
    void editStateChanged();

protected:
    bool event(QEvent *event) override;
    bool viewportEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    struct Marker {
        QTextCursor range;
        bool error = true;
        QString message;
    };
    // What a line of the margin shows: an error marker if any of its diagnostics is one.
    struct LineMarks {
        bool error = false;
        QStringList messages;
    };

    std::map<int, LineMarks> marksByLine() const;
    void updateMarginWidth();
    void placeMargin();
    void updateMargin(const QRect &rect, int dy);
    void documentChanged();
    void reload();
    // Shows text by replacing only the part that differs from what is shown, so that the
    // cursor and the scroll position stay where they were.
    void showText(const QString &text);
    void textEdited();
    void updateSelections();

    PlanDocument *m_document;
    LineMargin *m_margin;
    std::vector<Marker> m_markers;
    bool m_edited = false;
    bool m_behind = false;
    bool m_reloading = false;
};

} // namespace yalta::editor
