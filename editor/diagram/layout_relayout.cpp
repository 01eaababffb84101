// LayoutEngine::relayout: the layout after an edit, from the layout before it (issue 15,
// item 4). Ids are paths (semantics.md §7), so an edit inside the subtree at changedId
// leaves every node outside it as it was, with the same id: only the changed subtree is
// measured and placed again; its ancestors are sized again from their children's sizes
// (the changed child's new one, the others' from `before`) and draw their own parts
// again; every other subtree keeps its boxes and links, moved (NodeBox::translate) by
// what the change displaced it. The boxes are edited in place in the vector of `before`:
// the changed subtree's range is replaced, the boxes after it shift by the difference in
// count (their parent indices with them), and nothing else is copied. Coordinates are multiples of small powers of two (sizes
// are whole, centres halve them), so a moved box is exactly the box a whole layout makes.

#include "editor/diagram/layout_engine.h"

#include <algorithm>
#include <charconv>
#include <optional>

namespace yalta::editor::diagram {

namespace {

using lang::Node;

constexpr int kNone = -1;

// The child indices from root down to the node whose id is `id`; none when id does not
// name a node of this term.
std::optional<std::vector<std::size_t>> pathTo(const Node &root, std::string_view id) {
    if (id.substr(0, root.id.size()) != root.id)
        return std::nullopt;
    std::string_view rest = id.substr(root.id.size());
    std::vector<std::size_t> path;
    const Node *node = &root;
    while (!rest.empty()) {
        if (rest.front() != '.')
            return std::nullopt;
        rest.remove_prefix(1);
        std::size_t index = 0;
        const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), index);
        if (error != std::errc() || end == rest.data() || index >= node->children.size())
            return std::nullopt;
        rest.remove_prefix(static_cast<std::size_t>(end - rest.data()));
        node = &node->children[index];
        path.push_back(index);
    }
    if (node->id != id)
        return std::nullopt;
    return path;
}

// One past the last box of the subtree whose root is boxes[first] (boxes in preorder).
std::size_t subtreeEnd(const std::vector<NodeBox> &boxes, std::size_t first) {
    const int depth = boxes[first].depth;
    std::size_t end = first + 1;
    while (end < boxes.size() && boxes[end].depth > depth)
        ++end;
    return end;
}

} // namespace

// nodes[k] is the changed node's ancestor at depth k, the last one the changed node;
// for an ancestor, childSizes are its children's sizes after the edit, and kept[k][i]
// the boxes and links its child i (off the path) has in `before`, with the amount they
// move.
struct LayoutEngine::EditPath {
    std::vector<std::size_t> ancestorBox; // each ancestor's box in `before`
    std::size_t first = 0, end = 0;       // the changed subtree's boxes in `before`
    struct Kept {
        std::size_t first = 0, end = 0; // boxes in `before`
        std::size_t firstLink = 0, endLink = 0; // links in `before` of the pars among them
        QPointF by;
    };
    std::vector<const Node *> nodes;
    std::vector<std::size_t> path;
    std::vector<QSizeF> sizes;
    std::vector<std::vector<QSizeF>> childSizes;
    std::vector<std::vector<Kept>> kept;
};

DiagramLayout LayoutEngine::relayout(DiagramLayout before,
                                     const Node &root,
                                     const lang::Program &program,
                                     const lang::ClassDecl *owner,
                                     const std::string &changedId) {
    const std::optional<std::vector<std::size_t>> path = pathTo(root, changedId);
    // An edit of the root is an edit of the whole term.
    if (!path || path->empty() || before.boxes.empty() || before.boxes.front().id != root.id)
        return layoutTerm(root, program, owner);

    EditPath edit;
    edit.path = *path;
    edit.nodes.push_back(&root);
    for (std::size_t index : edit.path)
        edit.nodes.push_back(&edit.nodes.back()->children[index]);
    const std::size_t last = edit.nodes.size() - 1;
    edit.sizes.resize(edit.nodes.size());
    edit.childSizes.resize(last);
    edit.kept.resize(last);

    // Where each old par's links are, by the par's place in `before` (links come par by
    // par in preorder, so those of a subtree's pars are one run). Every look-up in
    // `before` is done here, before its boxes move: its index views their ids.
    std::vector<int> linkPar(before.syncs.size());
    for (std::size_t i = 0; i < before.syncs.size(); ++i)
        linkPar[i] = before.find(before.syncs[i].parId);
    if (std::find(linkPar.begin(), linkPar.end(), kNone) != linkPar.end()
        || !std::is_sorted(linkPar.begin(), linkPar.end()))
        return layoutTerm(root, program, owner);
    const int changed = before.find(changedId);
    if (changed < 0)
        return layoutTerm(root, program, owner);
    edit.first = static_cast<std::size_t>(changed);
    edit.end = subtreeEnd(before.boxes, edit.first);
    for (std::size_t k = 0; k < last; ++k) {
        const Node &node = *edit.nodes[k];
        const int box = before.find(node.id);
        if (box < 0)
            return layoutTerm(root, program, owner);
        edit.ancestorBox.push_back(static_cast<std::size_t>(box));
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            EditPath::Kept kept;
            if (i != edit.path[k]) {
                const int first = before.find(node.children[i].id);
                if (first < 0)
                    return layoutTerm(root, program, owner);
                kept.first = static_cast<std::size_t>(first);
                kept.end = subtreeEnd(before.boxes, kept.first);
                const auto from = std::lower_bound(linkPar.begin(), linkPar.end(), first);
                const auto to =
                    std::lower_bound(from, linkPar.end(), static_cast<int>(kept.end));
                kept.firstLink = static_cast<std::size_t>(from - linkPar.begin());
                kept.endLink = static_cast<std::size_t>(to - linkPar.begin());
            }
            edit.kept[k].push_back(kept);
        }
    }

    useDeclarations(program, owner);
    m_measured.clear();
    m_boxes.clear();
    // The changed subtree, measured afresh; then its ancestors, bottom up.
    measure(*edit.nodes[last]);
    edit.sizes[last] = m_measured.front().size;
    for (std::size_t k = last; k-- > 0;) {
        const Node &node = *edit.nodes[k];
        std::vector<QSizeF> &sizes = edit.childSizes[k];
        for (std::size_t i = 0; i < node.children.size(); ++i)
            sizes.push_back(i == edit.path[k]
                                ? edit.sizes[k + 1]
                                : before.boxes[edit.kept[k][i].first].rect.size());
        edit.sizes[k] = sizeOf(node, sizes);
    }

    placeAlong(edit, before.boxes);

    DiagramLayout layout;
    layout.bounds = QRectF(QPointF(0, 0), edit.sizes.front());
    layout.boxes = std::move(before.boxes);
    m_drawn = last + m_measured.size();
    layout.index();
    linkAlong(edit, 0, before.syncs, layout);
    addLinkBounds(layout);
    m_measured.clear();
    m_boxes.clear();
    return layout;
}

// Top down: each ancestor's own box drawn again at its new rect (in place), which says
// where its children go and so by how much each kept subtree moves; then the changed
// subtree placed afresh and put in place of its old range, the boxes after it shifted.
void LayoutEngine::placeAlong(EditPath &edit, std::vector<NodeBox> &boxes) {
    const std::size_t last = edit.nodes.size() - 1;
    QPointF topLeft(0, 0);
    for (std::size_t k = 0; k < last; ++k) {
        NodeBox &box = boxes[edit.ancestorBox[k]];
        box.rect = QRectF(topLeft, edit.sizes[k]);
        box.title.clear();
        box.subtitle.clear();
        box.icon.clear();
        box.bars.clear();
        box.markers.clear();
        box.connectors.clear();
        box.captions.clear();
        const std::vector<QPointF> tops = placeParts(*edit.nodes[k], box, edit.childSizes[k]);
        for (std::size_t i = 0; i < tops.size(); ++i)
            if (i != edit.path[k])
                edit.kept[k][i].by = tops[i] - boxes[edit.kept[k][i].first].rect.topLeft();
        topLeft = tops[edit.path[k]];
    }

    // The changed subtree, numbered from its old place.
    m_boxes.clear();
    m_boxes.reserve(m_measured.size());
    m_base = static_cast<int>(edit.first);
    place(*edit.nodes[last], 0, topLeft, static_cast<int>(edit.ancestorBox[last - 1]),
          static_cast<int>(last));
    m_base = 0;
    const std::size_t oldCount = edit.end - edit.first, newCount = m_boxes.size();
    const auto tail = static_cast<std::ptrdiff_t>(edit.end);
    if (newCount > oldCount) {
        const std::size_t grow = newCount - oldCount;
        boxes.resize(boxes.size() + grow);
        std::move_backward(boxes.begin() + tail,
                           boxes.end() - static_cast<std::ptrdiff_t>(grow), boxes.end());
    } else if (newCount < oldCount) {
        const std::size_t shrink = oldCount - newCount;
        std::move(boxes.begin() + tail, boxes.end(),
                  boxes.begin() + tail - static_cast<std::ptrdiff_t>(shrink));
        boxes.resize(boxes.size() - shrink);
    }
    std::move(m_boxes.begin(), m_boxes.end(),
              boxes.begin() + static_cast<std::ptrdiff_t>(edit.first));
    m_boxes.clear();

    // The kept subtrees: moved, and those after the changed one renumbered (a parent in
    // the tail moved with it; an ancestor stands before the changed subtree).
    const auto shift = static_cast<std::ptrdiff_t>(newCount) - static_cast<std::ptrdiff_t>(oldCount);
    for (std::size_t k = 0; k < last; ++k)
        for (std::size_t i = 0; i < edit.kept[k].size(); ++i) {
            if (i == edit.path[k])
                continue;
            const EditPath::Kept &kept = edit.kept[k][i];
            const bool after = kept.first >= edit.end;
            const std::ptrdiff_t offset = after ? shift : 0;
            for (std::size_t j = kept.first; j < kept.end; ++j) {
                NodeBox &box = boxes[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(j) + offset)];
                if (after && box.parent >= static_cast<int>(edit.end))
                    box.parent += static_cast<int>(shift);
                if (!kept.by.isNull())
                    box.translate(kept.by);
            }
        }
}

// The links in the order a whole layout makes them (par by par in preorder): an
// ancestor's own anew (its branches may have moved apart), the changed subtree's anew,
// the others' moved with their par.
void LayoutEngine::linkAlong(const EditPath &edit,
                             std::size_t k,
                             std::vector<SyncLink> &before,
                             DiagramLayout &layout) const {
    const Node &node = *edit.nodes[k];
    if (k + 1 == edit.nodes.size()) {
        addSyncLinks(node, layout);
        return;
    }
    addParLinks(node, layout);
    for (std::size_t i = 0; i < node.children.size(); ++i) {
        if (i == edit.path[k]) {
            linkAlong(edit, k + 1, before, layout);
            continue;
        }
        const EditPath::Kept &kept = edit.kept[k][i];
        for (std::size_t j = kept.firstLink; j < kept.endLink; ++j) {
            SyncLink &moved = layout.syncs.emplace_back(std::move(before[j]));
            moved.translate(kept.by);
        }
    }
}

} // namespace yalta::editor::diagram
