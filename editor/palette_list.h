#pragma once

#include <QListWidget>

namespace yalta::editor {

// The palette's list: dragging an entry carries its name as kMimeType (and as plain
// text), which the diagram accepts as a drop (PaletteDock watches the diagram's view).
class PaletteList : public QListWidget {
    Q_OBJECT

public:
    static constexpr const char *kMimeType = "application/x-yalta-palette-entry";

    explicit PaletteList(QWidget *parent = nullptr);

    // Public, so that a drop can be made without a drag (tests).
    QStringList mimeTypes() const override;
    QMimeData *mimeData(const QList<QListWidgetItem *> &items) const override;
};

} // namespace yalta::editor
