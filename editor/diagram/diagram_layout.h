#pragma once

#include "lang/declarations.h"

#include <QPointF>
#include <QRectF>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::editor::diagram {

// How a node is drawn. Actions get one shape per kind so that atomic, continuous and
// composite actions differ at a glance.
enum class BoxShape { Seq, Par, Cond, Alt, Tq, Atomic, Continuous, Composite, React, Nothing };

// A line a container draws between its parts (seq arrows, branch lines, the tq loop).
struct Connector {
    std::vector<QPointF> points;
    bool arrowHead = false; // at the last point

    bool operator==(const Connector &other) const = default;
};

enum class CaptionRole {
    Construct,    // "par G1", "alt 1: operator's choice"
    Guard,        // a cond branch's condition, a tq's loop condition
    BranchNumber, // an alt branch's number
};

struct Caption {
    QRectF rect;
    std::string text;
    CaptionRole role = CaptionRole::Construct;

    bool operator==(const Caption &other) const = default;
};

// One node of the plan term, placed: what a scene item paints. Coordinates are the
// scene's; every part (bars, captions, connectors) lies inside rect.
struct NodeBox {
    std::string id; // the stable id of semantics.md §7
    BoxShape shape = BoxShape::Nothing;
    QRectF rect;
    int parent = -1; // index of the enclosing box, -1 for the root
    int depth = 0;
    std::string title;           // action instance, event
    std::string subtitle;        // action class
    std::string icon;            // icon name (resources/icons/diagram/NAME.svg), actions only
    std::vector<QRectF> bars;    // par fork and join bars
    std::vector<QRectF> markers; // cond decision diamonds, the alt choice mark
    std::vector<Connector> connectors;
    std::vector<Caption> captions;

    bool operator==(const NodeBox &other) const = default;
    // Moves every part by the same amount (an edit before the node displaced it).
    void translate(QPointF by);
    // Whether the two draw the same: all but `parent`, an index into the layout's boxes
    // that moves whenever a node is added or removed before this one.
    bool drawsAs(const NodeBox &other) const {
        return id == other.id && shape == other.shape && rect == other.rect
               && depth == other.depth && title == other.title && subtitle == other.subtitle
               && icon == other.icon && bars == other.bars && markers == other.markers
               && connectors == other.connectors && captions == other.captions;
    }
};

// A synchronisation rule of a par drawn between its two actions: a cubic curve from
// `from` to `to` whose two inner control points are the thirds of the segment moved by
// bend (zero: a straight line), so that a link can arch over the boxes in its way.
struct SyncLink {
    lang::SyncKind kind = lang::SyncKind::Before;
    std::string syncName;
    std::string parId;  // the par whose rule it is: its links move with it
    std::string fromId; // node ids of the two act nodes
    std::string toId;
    QPointF from;
    QPointF to;
    QPointF bend;

    QPointF control1() const { return from + (to - from) / 3 + bend; }
    QPointF control2() const { return from + (to - from) * 2 / 3 + bend; }
    void translate(QPointF by) {
        from += by;
        to += by;
    }
    bool operator==(const SyncLink &other) const = default;
};

// The whole diagram of one plan term: boxes in preorder (a parent before its children),
// then the sync links in rule order, par by par. Plain data, deterministic for a given
// term and text measure.
struct DiagramLayout {
    std::vector<NodeBox> boxes;
    std::vector<SyncLink> syncs;
    QRectF bounds;

    DiagramLayout() = default;
    // A copy indexes its own boxes. A move keeps the index: moving the vector keeps its
    // elements (and the ids the index views) where they are.
    DiagramLayout(const DiagramLayout &other);
    DiagramLayout &operator=(const DiagramLayout &other);
    DiagramLayout(DiagramLayout &&) noexcept = default;
    DiagramLayout &operator=(DiagramLayout &&) noexcept = default;

    // The box of a node id, or -1. Valid once index() has run over the final boxes.
    int find(std::string_view id) const;
    void index();

    bool operator==(const DiagramLayout &other) const {
        return boxes == other.boxes && syncs == other.syncs && bounds == other.bounds;
    }

private:
    std::unordered_map<std::string_view, int> m_byId; // views boxes[i].id
};

} // namespace yalta::editor::diagram
