#include "editor/diagram/insertion_points.h"

#include <cmath>

namespace yalta::editor::diagram {

namespace {

using Kind = commands::InsertionTarget::Kind;

// Half the layout's gap between two instructions, and between two branches: a point
// there sits on the arrow, or in the gap.
constexpr double kHalfSeqGap = 13;
constexpr double kHalfBranchGap = 14;

void addSeqPoints(const DiagramLayout &layout,
                  const NodeBox &seq,
                  const std::vector<int> &children,
                  std::vector<InsertionPoint> &points) {
    const double x = seq.rect.center().x();
    auto child = [&](std::size_t i) -> const NodeBox & {
        return layout.boxes[static_cast<std::size_t>(children[i])];
    };
    if (children.empty()) {
        points.push_back({{Kind::Instruction, seq.id, 0}, seq.rect.center()});
        return;
    }
    if (children.size() == 1 && child(0).shape == BoxShape::Nothing) {
        points.push_back({{Kind::Body, seq.id, 0}, child(0).rect.center()});
        return;
    }
    points.push_back(
        {{Kind::Instruction, seq.id, 0}, QPointF(x, child(0).rect.top() - kHalfSeqGap)});
    for (std::size_t i = 1; i < children.size(); ++i)
        points.push_back({{Kind::Instruction, seq.id, i},
                          QPointF(x, (child(i - 1).rect.bottom() + child(i).rect.top()) / 2)});
    points.push_back({{Kind::Instruction, seq.id, children.size()},
                      QPointF(x, child(children.size() - 1).rect.bottom() + kHalfSeqGap)});
}

// The fork's height: a par's fork bar, a cond's or an alt's fan line (the end of the
// line that leaves its mark).
double forkY(const NodeBox &box) {
    if (box.shape == BoxShape::Par && !box.bars.empty())
        return box.bars.front().center().y();
    if (!box.connectors.empty() && !box.connectors.front().points.empty())
        return box.connectors.front().points.back().y();
    return box.rect.top();
}

void addBranchPoints(const DiagramLayout &layout,
                     const NodeBox &choice,
                     const std::vector<int> &branches,
                     std::vector<InsertionPoint> &points) {
    const double y = forkY(choice);
    auto branch = [&](std::size_t i) -> const QRectF & {
        return layout.boxes[static_cast<std::size_t>(branches[i])].rect;
    };
    if (branches.empty()) {
        points.push_back({{Kind::Branch, choice.id, 0}, QPointF(choice.rect.center().x(), y)});
        return;
    }
    points.push_back({{Kind::Branch, choice.id, 0}, QPointF(branch(0).left() - kHalfBranchGap, y)});
    for (std::size_t i = 1; i < branches.size(); ++i)
        points.push_back({{Kind::Branch, choice.id, i},
                          QPointF((branch(i - 1).right() + branch(i).left()) / 2, y)});
    points.push_back({{Kind::Branch, choice.id, branches.size()},
                      QPointF(branch(branches.size() - 1).right() + kHalfBranchGap, y)});
}

} // namespace

std::vector<InsertionPoint> insertionPoints(const DiagramLayout &layout) {
    std::vector<std::vector<int>> children(layout.boxes.size());
    for (std::size_t i = 0; i < layout.boxes.size(); ++i)
        if (const int parent = layout.boxes[i].parent; parent >= 0)
            children[static_cast<std::size_t>(parent)].push_back(static_cast<int>(i));
    std::vector<InsertionPoint> points;
    for (std::size_t i = 0; i < layout.boxes.size(); ++i) {
        const NodeBox &box = layout.boxes[i];
        switch (box.shape) {
        case BoxShape::Seq:
            addSeqPoints(layout, box, children[i], points);
            break;
        case BoxShape::Par:
        case BoxShape::Cond:
        case BoxShape::Alt:
            addBranchPoints(layout, box, children[i], points);
            break;
        default:
            break;
        }
    }
    return points;
}

int nearestInsertionPoint(const std::vector<InsertionPoint> &points,
                          QPointF pos,
                          double maxDistance) {
    int best = -1;
    double bestDistance = maxDistance;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double distance = std::hypot(points[i].at.x() - pos.x(), points[i].at.y() - pos.y());
        if (distance < bestDistance || (best < 0 && distance <= maxDistance)) {
            best = static_cast<int>(i);
            bestDistance = distance;
        }
    }
    return best;
}

} // namespace yalta::editor::diagram
