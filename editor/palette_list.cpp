#include "editor/palette_list.h"

#include <QMimeData>

namespace yalta::editor {

PaletteList::PaletteList(QWidget *parent)
    : QListWidget(parent) {
    setDragEnabled(true);
    setDragDropMode(DragOnly);
}

QStringList PaletteList::mimeTypes() const {
    return {QString::fromLatin1(kMimeType), QStringLiteral("text/plain")};
}

QMimeData *PaletteList::mimeData(const QList<QListWidgetItem *> &items) const {
    if (items.isEmpty())
        return nullptr;
    auto *mime = new QMimeData;
    mime->setData(QString::fromLatin1(kMimeType), items.front()->text().toUtf8());
    mime->setText(items.front()->text());
    return mime;
}

} // namespace yalta::editor
