#include "editor/diagram/box_navigation.h"

#include <cmath>
#include <limits>

namespace yalta::editor::diagram {

int neighbourBox(const DiagramLayout &layout, int from, Direction direction) {
    if (from < 0 || static_cast<std::size_t>(from) >= layout.boxes.size())
        return -1;
    const QRectF start = layout.boxes[static_cast<std::size_t>(from)].rect;
    int best = -1;
    double bestScore = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < layout.boxes.size(); ++i) {
        const NodeBox &box = layout.boxes[i];
        if (static_cast<int>(i) == from || box.shape == BoxShape::Seq)
            continue;
        const double dx = box.rect.center().x() - start.center().x();
        const double dy = box.rect.top() - start.top();
        double along = 0, across = 0;
        switch (direction) {
        case Direction::Up:
            along = -dy;
            across = dx;
            break;
        case Direction::Down:
            along = dy;
            across = dx;
            break;
        case Direction::Left:
            along = -dx;
            across = dy;
            break;
        case Direction::Right:
            along = dx;
            across = dy;
            break;
        }
        if (along <= 0.5)
            continue;
        const double score = along + 2 * std::abs(across);
        if (score < bestScore) {
            bestScore = score;
            best = static_cast<int>(i);
        }
    }
    return best;
}

} // namespace yalta::editor::diagram
