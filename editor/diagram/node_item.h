#pragma once

#include "editor/diagram/diagram_layout.h"
#include "exec/node_status.h"

#include <QGraphicsItem>
#include <optional>

namespace yalta::editor::diagram {

class DiagramStyle;

// The scene item of one plan node, keyed by its stable id: it paints its box (an action,
// a react, a nothing) or its construct's own parts (bars, marks, captions, the arrows
// between its children). Items are flat in the scene, not nested, so that the monitor
// finds one by id and recolours it alone (setStatus) without touching the others. Far
// out it paints only coloured blocks (level of detail), so that a fit-all view of a
// plan of thousands of actions repaints in a frame.
class NodeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };

    NodeItem(NodeBox box, const DiagramStyle &style);

    const NodeBox &box() const { return m_box; }
    // Moves the item to another place or node (the scene reuses items across layouts).
    void setBox(const NodeBox &box);
    const std::string &nodeId() const { return m_box.id; }

    // The run status shown on the node (semantics.md §7); none in Edit mode.
    void setStatus(std::optional<exec::NodeStatus> status);
    std::optional<exec::NodeStatus> status() const { return m_status; }
    // A loop's iteration count, shown on a tq; 0 shows none.
    void setIteration(int iteration);
    int iteration() const { return m_iteration; }
    // Run mode's animation of a running action: its border pulses between two widths.
    void setPulse(bool wide);
    bool pulse() const { return m_pulse; }

    // What the diagram's tooltip says of the node (made when asked: a tooltip stored in
    // every item would cost thousands of strings per layout).
    QString toolTipText() const;

    // What the item paints far out (level of detail below isFar): blocks, no text. The
    // minimap draws the items so, without the scene's per-item set-up.
    static bool isFar(double levelOfDetail);
    void paintFar(QPainter *painter, bool selected) const;

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    void describe();
    void paintConnectors(QPainter *painter, bool detailed) const;
    void paintCaptions(QPainter *painter) const;
    void paintAction(QPainter *painter, bool detailed, bool icons) const;
    void paintReact(QPainter *painter, bool detailed) const;
    void paintNothing(QPainter *painter, bool detailed) const;
    void paintConstruct(QPainter *painter, bool detailed) const;
    void paintSelection(QPainter *painter) const;

    NodeBox m_box;
    const DiagramStyle &m_style;
    std::optional<exec::NodeStatus> m_status;
    int m_iteration = 0;
    bool m_pulse = false;
};

} // namespace yalta::editor::diagram
