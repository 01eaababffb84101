#include "editor/list_rows.h"

#include <QListWidget>
#include <algorithm>

namespace yalta::editor {

namespace {

// How far past the next unmatched row an item is looked for: enough for the rows an edit
// adds or removes at one place, and a bound on the work when every row changed.
constexpr int kLookAhead = 64;

} // namespace

bool updateListRows(QListWidget &list,
                    int count,
                    const std::function<bool(const QListWidgetItem &item, int row)> &shows,
                    const std::function<QListWidgetItem *(int row)> &make) {
    bool changed = false;
    // The rows before `row` show the wanted ones; the items from `row` on are still to match.
    for (int row = 0; row < count; ++row) {
        int match = -1;
        const int end = std::min(list.count(), row + kLookAhead);
        for (int j = row; j < end && match < 0; ++j)
            if (shows(*list.item(j), row))
                match = j;
        if (match < 0) {
            list.insertItem(row, make(row));
            changed = true;
            continue;
        }
        for (int j = match - 1; j >= row; --j) {
            delete list.takeItem(j);
            changed = true;
        }
    }
    while (list.count() > count) {
        delete list.takeItem(list.count() - 1);
        changed = true;
    }
    return changed;
}

} // namespace yalta::editor
