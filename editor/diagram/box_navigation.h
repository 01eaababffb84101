#pragma once

#include "editor/diagram/diagram_layout.h"

namespace yalta::editor::diagram {

enum class Direction { Up, Down, Left, Right };

// The box the arrow keys go to from box `from` (gui.md §5: keyboard access): the nearest
// box whose top edge (Up, Down) or centre (Left, Right) lies that way, a sideways offset
// counting twice as much as a distance along the direction. Seq boxes are skipped: they
// frame instructions but draw nothing of their own. -1 when there is none.
int neighbourBox(const DiagramLayout &layout, int from, Direction direction);

} // namespace yalta::editor::diagram
