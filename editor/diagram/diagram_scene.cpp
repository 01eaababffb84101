#include "editor/diagram/diagram_scene.h"

#include "editor/diagram/layout_engine.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram/sync_item.h"
#include "editor/large_stack_call.h"

#include <QGraphicsSceneHelpEvent>
#include <QGraphicsView>
#include <QToolTip>
#include <unordered_set>

namespace yalta::editor::diagram {

namespace {

constexpr double kMargin = 24;

} // namespace

DiagramScene::DiagramScene(QObject *parent)
    : PaperScene(parent) {
    // No BSP tree: an edit early in a large plan moves every box after it, and the tree
    // had to be built again each time (some 40 ms at 50,000 boxes, more than the
    // layout); without it a paint or a click looks through the items in a line, a few
    // milliseconds at 50,000 (issue 15, item 4).
    setItemIndexMethod(NoIndex);
    applyColours();
}

// The items paint with the style's colours: a repaint is all they need.
void DiagramScene::applyColours() {
    m_style.setDark(dark());
    setBackgroundBrush(m_style.paper());
    update();
}

// The layout recurses once per level of the term, as deep as a file may nest (10,000
// lists): on the readers' large stack (large_stack_call.h). Plain data, no item made.
void DiagramScene::showPlan(const lang::Program &program) {
    LayoutEngine engine(m_style);
    showLayout(onLargeStack([&] { return engine.layoutPlan(program); }));
    m_boxesDrawn = engine.boxesDrawn();
}

void DiagramScene::showEditedPlan(const lang::Program &program, const std::string &changedId) {
    if (!program.plan) {
        showPlan(program);
        return;
    }
    LayoutEngine engine(m_style);
    DiagramLayout before = std::move(m_layout);
    m_layout = DiagramLayout();
    showLayout(onLargeStack([&] {
        return engine.relayout(std::move(before), program.plan->body, program, nullptr, changedId);
    }));
    m_boxesDrawn = engine.boxesDrawn();
}

std::string DiagramScene::rootId() const {
    return m_layout.boxes.empty() ? std::string() : m_layout.boxes.front().id;
}

void DiagramScene::showTerm(const lang::Node &root,
                            const lang::Program &program,
                            const lang::ClassDecl *owner) {
    LayoutEngine engine(m_style);
    showLayout(onLargeStack([&] { return engine.layoutTerm(root, program, owner); }));
    m_boxesDrawn = engine.boxesDrawn();
}

// Only what changed is touched (issue 15, item 4): a node whose box is the same as before
// keeps its item as it was (no geometry change, no repaint); a node that moved or changed
// gets its box on the item that showed its id; new nodes take the items of the ids that
// are gone, and only then are items made or deleted (deleting thousands one by one is
// quadratic in QGraphicsScene). The scene keeps no index to update (see the
// constructor). Statuses and the selection stay with the node ids.
void DiagramScene::showLayout(DiagramLayout layout) {
    const std::vector<std::string> selected = selectedIds();
    std::unordered_map<std::string, std::pair<std::optional<exec::NodeStatus>, int>> statuses;
    for (const NodeItem *item : m_nodeItems)
        if (item->status() || item->iteration())
            statuses.emplace(item->nodeId(), std::make_pair(item->status(), item->iteration()));

    m_layout = std::move(layout);
    const std::size_t boxes = m_layout.boxes.size(), links = m_layout.syncs.size();
    m_byId.clear(); // it views the items' ids, which setBox() may change
    std::vector<NodeItem *> items(boxes, nullptr);
    // The items whose node stands at the same place counted from the start or from the
    // end are taken without a look-up: after an edit, all but the changed subtree's
    // (ids are paths, and the nodes before and after it keep theirs, in preorder).
    const std::size_t shown = m_nodeItems.size();
    std::size_t head = 0, tail = 0;
    while (head < boxes && head < shown && m_nodeItems[head]->nodeId() == m_layout.boxes[head].id)
        ++head;
    while (tail < boxes - head && tail < shown - head
           && m_nodeItems[shown - 1 - tail]->nodeId() == m_layout.boxes[boxes - 1 - tail].id)
        ++tail;
    for (std::size_t i = 0; i < head; ++i)
        items[i] = m_nodeItems[i];
    for (std::size_t j = 0; j < tail; ++j)
        items[boxes - 1 - j] = m_nodeItems[shown - 1 - j];
    // The others by id.
    std::unordered_map<std::string_view, NodeItem *> previous;
    previous.reserve(shown - head - tail);
    for (std::size_t i = head; i < shown - tail; ++i)
        previous.emplace(m_nodeItems[i]->nodeId(), m_nodeItems[i]);
    for (std::size_t i = head; i < boxes - tail; ++i) {
        const auto it = previous.find(m_layout.boxes[i].id);
        if (it != previous.end() && it->second) {
            items[i] = it->second;
            it->second = nullptr; // taken
        }
    }
    std::vector<NodeItem *> spare; // the items of ids that are gone, in their old order
    for (std::size_t i = head; i < shown - tail; ++i)
        if (const auto it = previous.find(m_nodeItems[i]->nodeId()); it->second)
            spare.push_back(m_nodeItems[i]);
    std::size_t nextSpare = 0;
    for (std::size_t i = 0; i < boxes; ++i) {
        const NodeBox &box = m_layout.boxes[i];
        if (!items[i] && nextSpare < spare.size())
            items[i] = spare[nextSpare++];
        if (items[i]) {
            items[i]->setBox(box); // nothing when the box is the same
        } else {
            items[i] = new NodeItem(box, m_style);
            addItem(items[i]);
        }
    }
    m_nodeItems = std::move(items);
    m_byId.reserve(boxes);
    for (NodeItem *item : m_nodeItems) {
        m_byId.emplace(item->nodeId(), item);
        const auto kept = statuses.find(item->nodeId());
        item->setStatus(kept == statuses.end() ? std::nullopt : kept->second.first);
        item->setIteration(kept == statuses.end() ? 0 : kept->second.second);
    }
    // Out of the tables first: a delete may announce a selection change.
    for (std::size_t k = nextSpare; k < spare.size(); ++k)
        delete spare[k];
    while (m_syncItems.size() > links) {
        SyncItem *item = m_syncItems.back();
        m_syncItems.pop_back();
        delete item;
    }
    for (std::size_t i = 0; i < links; ++i) {
        if (i < m_syncItems.size()) {
            m_syncItems[i]->setLink(m_layout.syncs[i]);
        } else {
            m_syncItems.push_back(new SyncItem(m_layout.syncs[i], m_style));
            addItem(m_syncItems.back());
        }
    }
    setSceneRect(m_layout.bounds.adjusted(-kMargin, -kMargin, kMargin, kMargin));
    selectIds(selected);
}

// The tooltip of the topmost node, rule or badge under the cursor, made only when asked.
void DiagramScene::helpEvent(QGraphicsSceneHelpEvent *event) {
    const auto *view =
        event->widget() ? qobject_cast<QGraphicsView *>(event->widget()->parentWidget()) : nullptr;
    const QTransform transform = view ? view->transform() : QTransform();
    QString text;
    for (QGraphicsItem *item :
         items(event->scenePos(), Qt::IntersectsItemShape, Qt::DescendingOrder, transform)) {
        if (item->type() == NodeItem::Type)
            text = static_cast<NodeItem *>(item)->toolTipText();
        else if (item->type() == SyncItem::Type)
            text = static_cast<SyncItem *>(item)->toolTipText();
        else
            text = item->toolTip(); // the editor's own items (diagnostic badges)
        if (!text.isEmpty())
            break;
    }
    if (text.isEmpty())
        QToolTip::hideText();
    else
        QToolTip::showText(event->screenPos(), text, event->widget());
    event->setAccepted(!text.isEmpty());
}

DiagramScene::~DiagramScene() {
    // QGraphicsScene's destructor deletes the items and may announce a selection change
    // on the way: by then this scene must not hand out its item pointers any more.
    forgetItems();
    blockSignals(true);
}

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
