#pragma once

#include <QDockWidget>
#include <cstddef>

class QListWidget;
class QListWidgetItem;

namespace yalta::editor {

class PlanDocument;

// The diagnostics panel (language.md §5): one row per diagnostic of the document, in
// file order, written `LINE:COL: error|warning: message`; past kShownDiagnostics, one
// last row says how many more there are. It rebuilds its list whenever the document
// emits changed(); the document must outlive it. Clicking a row (or pressing Enter on it)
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
    void reload();
    void activate(QListWidgetItem *item);

    PlanDocument *m_document;
    QListWidget *m_list;
};

} // namespace yalta::editor
