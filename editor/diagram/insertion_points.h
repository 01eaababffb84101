#pragma once

#include "editor/commands/insertion_target.h"
#include "editor/diagram/diagram_layout.h"

#include <QPointF>
#include <vector>

namespace yalta::editor::diagram {

// A drop target of the diagram (gui.md §2): where it is drawn and what it inserts at.
struct InsertionPoint {
    commands::InsertionTarget target;
    QPointF at; // scene coordinates

    bool operator==(const InsertionPoint &other) const = default;
};

// Every insertion point of a laid-out term, computed from the layout alone so that it
// can be tested without a scene or a mouse: on each seq, one before its first
// instruction, one on every arrow between two, one after its last; a seq that holds
// only `nothing` one on that `nothing` (a drop replaces it), an empty seq one in it; on
// each par, cond and alt one new-branch slot left of, between and right of its branches,
// on its fork. In preorder of their containers, then left to right or top to bottom.
std::vector<InsertionPoint> insertionPoints(const DiagramLayout &layout);

// The point nearest pos, no farther than maxDistance; -1
// when none is.
int nearestInsertionPoint(const std::vector<InsertionPoint> &points,
                          QPointF pos,
                          double maxDistance);

} // namespace yalta::editor::diagram
