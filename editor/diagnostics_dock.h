#pragma once

#include <QDockWidget>
#include <cstddef>
#include <vector>

class QListWidget;
class QListWidgetItem;

namespace yalta::editor {

class PlanDocument;

// The diagnostics panel (language.md §5): one row per diagnostic of the document, in
// file order, written `LINE:COL: error|warning: message`; past kShownDiagnostics, one
// last row says how many more there are. After each edit of the document (and a save,
// which can rename it) it makes anew only the rows that differ from what it showed; the
// document must outlive it. Clicking a row (or pressing Enter on it)
// emits diagnosticActivated() with that diagnostic's place, which the main window sends
// to the text view.
class DiagnosticsDock : public QDockWidget {
    Q_OBJECT

public:
    // At most this many rows; a last one says how many more there are.
    static constexpr std::size_t kShownDiagnostics = 100;

    explicit DiagnosticsDock(PlanDocument *document, QWidget *parent = nullptr);

signals:
    void diagnosticActivated(int line, int column);

private:
    struct Row;
    std::vector<Row> rows() const;
    void reload();
    void activate(QListWidgetItem *item);

    PlanDocument *m_document;
    QListWidget *m_list;
};

} // namespace yalta::editor
