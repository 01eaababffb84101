#pragma once

#include <functional>

class QListWidget;
class QListWidgetItem;

namespace yalta::editor {

// Brings a list widget to `count` rows by making anew only the rows that differ (issue
// 15): a row that already shows what one of the wanted rows should (shows(item, row)),
// found in order within a short look-ahead, keeps its item, and with it the selection and
// the scroll position; the rows no longer wanted are taken out, and the wanted rows that
// no item shows are made (make(row): an item not yet in any list). Returns whether any row
// was taken out or made.
bool updateListRows(QListWidget &list,
                    int count,
                    const std::function<bool(const QListWidgetItem &item, int row)> &shows,
                    const std::function<QListWidgetItem *(int row)> &make);

} // namespace yalta::editor
