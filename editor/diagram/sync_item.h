#pragma once

#include "editor/diagram/diagram_layout.h"

#include <QGraphicsItem>
#include <QPainterPath>

namespace yalta::editor::diagram {

class DiagramStyle;

// The scene item of one synchronisation rule of a par, between its two actions: a
// `before` rule is a dashed arrow from the first action to the second, a `with` rule a
// dashed double line (gui.md §1). Drawn above the nodes; left out far out.
class SyncItem : public QGraphicsItem {
public:
    enum { Type = UserType + 2 };

    SyncItem(SyncLink link, const DiagramStyle &style);

    const SyncLink &link() const { return m_link; }
    void setLink(SyncLink link);

    QString toolTipText() const;

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    void describe();
    QPainterPath path() const;

    SyncLink m_link;
    const DiagramStyle &m_style;
};

} // namespace yalta::editor::diagram
