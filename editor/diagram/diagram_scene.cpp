#include "editor/diagram/diagram_scene.h"

#include "editor/diagram/layout_engine.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram/sync_item.h"

#include <unordered_set>

namespace yalta::editor::diagram {

namespace {

constexpr double kMargin = 24;

} // namespace

DiagramScene::DiagramScene(QObject *parent)
    : QGraphicsScene(parent) {
    setBackgroundBrush(QColor(0xfc, 0xfc, 0xfd));
}

void DiagramScene::showPlan(const lang::Program &program) {
    LayoutEngine engine(m_style);
    showLayout(engine.layoutPlan(program));
}

void DiagramScene::showTerm(const lang::Node &root,
                            const lang::Program &program,
                            const lang::ClassDecl *owner) {
    LayoutEngine engine(m_style);
    showLayout(engine.layoutTerm(root, program, owner));
}

void DiagramScene::showLayout(DiagramLayout layout) {
    const std::vector<std::string> selected = selectedIds();
    std::unordered_map<std::string, std::pair<std::optional<exec::NodeStatus>, int>> statuses;
    for (const NodeItem *item : m_nodeItems)
        if (item->status() || item->iteration())
            statuses.emplace(item->nodeId(), std::make_pair(item->status(), item->iteration()));

    forgetItems();
    clear(); // deletes the items
    m_layout = std::move(layout);
    m_nodeItems.reserve(m_layout.boxes.size());
    m_byId.reserve(m_layout.boxes.size());
    for (const NodeBox &box : m_layout.boxes) {
        auto *item = new NodeItem(box, m_style);
        addItem(item);
        m_nodeItems.push_back(item);
        m_byId.emplace(box.id, item);
        const auto kept = statuses.find(box.id);
        if (kept != statuses.end()) {
            item->setStatus(kept->second.first);
            item->setIteration(kept->second.second);
        }
    }
    for (const SyncLink &link : m_layout.syncs) {
        auto *item = new SyncItem(link, m_style);
        addItem(item);
        m_syncItems.push_back(item);
    }
    setSceneRect(m_layout.bounds.adjusted(-kMargin, -kMargin, kMargin, kMargin));
    selectIds(selected);
}

DiagramScene::~DiagramScene() {
    // QGraphicsScene's destructor deletes the items and may announce a selection change
    // on the way: by then this scene must not hand out its item pointers any more.
    forgetItems();
    blockSignals(true);
}

// Empties the lists before the items go, since deleting a selected item emits
// selectionChanged() and the slots it reaches may ask for the selection.
void DiagramScene::forgetItems() {
    m_nodeItems.clear();
    m_syncItems.clear();
    m_byId.clear();
}

NodeItem *DiagramScene::nodeItem(const std::string &id) const {
    const auto it = m_byId.find(id);
    return it == m_byId.end() ? nullptr : it->second;
}

bool DiagramScene::setStatus(const std::string &id, std::optional<exec::NodeStatus> status) {
    NodeItem *item = nodeItem(id);
    if (!item)
        return false;
    item->setStatus(status);
    return true;
}

void DiagramScene::clearStatuses() {
    for (NodeItem *item : m_nodeItems) {
        item->setStatus(std::nullopt);
        item->setIteration(0);
    }
}

std::vector<std::string> DiagramScene::selectedIds() const {
    std::vector<std::string> ids;
    for (const NodeItem *item : m_nodeItems)
        if (item->isSelected())
            ids.push_back(item->nodeId());
    return ids;
}

void DiagramScene::selectIds(const std::vector<std::string> &ids) {
    const std::unordered_set<std::string> wanted(ids.begin(), ids.end());
    for (NodeItem *item : m_nodeItems)
        item->setSelected(wanted.count(item->nodeId()) > 0);
}

} // namespace yalta::editor::diagram
