#include "monitor/exact_value_delegate.h"

#include <QLineEdit>

namespace yalta::monitor {

void ExactValueDelegate::setEditorData(QWidget *editor, const QModelIndex &index) const {
    const QVariant exact = index.data(kExactRole);
    if (auto *line = qobject_cast<QLineEdit *>(editor); line && exact.isValid()) {
        line->setText(exact.toString());
        return;
    }
    QStyledItemDelegate::setEditorData(editor, index);
}

} // namespace yalta::monitor
