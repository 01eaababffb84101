#pragma once

// Dropping a palette entry on an insertion point of a diagram, as the mouse does: the
// drag enters the view's viewport and the drop lands there, so that the view's
// DropController handles it exactly as a user's drag.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/insertion_points.h"
#include "editor/palette_dock.h"
#include "editor/palette_list.h"

#include <QApplication>
#include <QDropEvent>
#include <QGraphicsView>
#include <QListWidget>
#include <QMimeData>
#include <gtest/gtest.h>
#include <memory>

namespace yalta::editor::test {

// The insertion point of target in the scene's layout; fails the test when there is none.
inline QPointF insertionPointOf(const diagram::DiagramScene &scene,
                                const commands::InsertionTarget &target) {
    for (const diagram::InsertionPoint &point : diagram::insertionPoints(scene.diagramLayout()))
        if (point.target == target)
            return point.at;
    ADD_FAILURE() << "no insertion point " << target.containerId << " " << target.index;
    return {};
}

// Drags the palette's entry onto the scene point `at` of the view (scrolled into sight
// first) and drops it there.
inline void
dropPaletteEntry(PaletteDock &palette, QGraphicsView &view, const QString &entry, QPointF at) {
    view.centerOn(at);
    const QPoint pos = view.mapFromScene(at);
    const QList<QListWidgetItem *> items = palette.list()->findItems(entry, Qt::MatchExactly);
    ASSERT_EQ(items.size(), 1) << entry.toStdString();
    const std::unique_ptr<QMimeData> data(
        static_cast<PaletteList *>(palette.list())->mimeData({items.front()}));
    QDragEnterEvent enter(pos, Qt::CopyAction, data.get(), Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view.viewport(), &enter);
    QDropEvent drop(QPointF(pos), Qt::CopyAction, data.get(), Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view.viewport(), &drop);
    EXPECT_TRUE(drop.isAccepted());
}

} // namespace yalta::editor::test
