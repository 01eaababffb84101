#pragma once

#include <QDockWidget>

class QLineEdit;
class QTableWidget;

namespace yalta::monitor {

class RunSession;

// The signal trace (gui.md §3): every input, output and operator input of the run as a
// row (step, time, direction, signal), filtered by a text box. It keeps the last kMaxRows
// rows, so that a long run's table stays cheap to update.
class TraceDock : public QDockWidget {
    Q_OBJECT

public:
    static constexpr int kMaxRows = 20000;

    explicit TraceDock(RunSession *session, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }
    QLineEdit *filterEdit() const { return m_filter; }

private:
    void add(long long step, double time, const QString &direction, const QString &text);
    void applyFilter();
    bool matches(int row) const;

    QTableWidget *m_table;
    QLineEdit *m_filter;
};

} // namespace yalta::monitor
