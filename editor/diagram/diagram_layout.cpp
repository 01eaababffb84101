#include "editor/diagram/diagram_layout.h"

namespace yalta::editor::diagram {

DiagramLayout::DiagramLayout(const DiagramLayout &other)
    : boxes(other.boxes)
    , syncs(other.syncs)
    , bounds(other.bounds) {
    index();
}

DiagramLayout &DiagramLayout::operator=(const DiagramLayout &other) {
    if (this != &other) {
        boxes = other.boxes;
        syncs = other.syncs;
        bounds = other.bounds;
        index();
    }
    return *this;
}

void NodeBox::translate(QPointF by) {
    rect.translate(by);
    for (QRectF &bar : bars)
        bar.translate(by);
    for (QRectF &marker : markers)
        marker.translate(by);
    for (Connector &connector : connectors)
        for (QPointF &point : connector.points)
            point += by;
    for (Caption &caption : captions)
        caption.rect.translate(by);
}

int DiagramLayout::find(std::string_view id) const {
    const auto it = m_byId.find(id);
    return it == m_byId.end() ? -1 : it->second;
}

void DiagramLayout::index() {
    m_byId.clear();
    m_byId.reserve(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i)
        m_byId.emplace(boxes[i].id, static_cast<int>(i));
}

} // namespace yalta::editor::diagram
