#pragma once

#include <QStyledItemDelegate>

namespace yalta::monitor {

// The KB view's value column shows numbers for reading (a few significant digits: `-0.25`,
// not `-0.25000000000000006`) and keeps the exact text in kExactRole, its tooltip; this
// delegate puts the exact text in the editor when the operator edits a value (issue 18).
class ExactValueDelegate : public QStyledItemDelegate {
    Q_OBJECT

public:
    static constexpr int kExactRole = Qt::UserRole + 2;

    using QStyledItemDelegate::QStyledItemDelegate;

    void setEditorData(QWidget *editor, const QModelIndex &index) const override;
};

} // namespace yalta::monitor
