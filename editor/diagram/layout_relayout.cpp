// LayoutEngine::relayout: the layout after an edit, from the layout before it (issue 15,
// item 4). Ids are paths (semantics.md §7), so an edit inside the subtree at changedId
// leaves every node outside it as it was, with the same id: only the changed subtree is
// measured and placed again; its ancestors are sized again from their children's sizes
// (the changed child's new one, the others' from `before`) and draw their own parts
// again; every other subtree keeps its boxes and links, moved (NodeBox::translate) by
// what the change displaced it. Coordinates are multiples of small powers of two (sizes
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
// for an ancestor, childSizes are its children's sizes after the edit, and old[i] the
// range its child i (off the path) had in `before`, with the amount it moves.
struct LayoutEngine::EditPath {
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
    if (!path || before.boxes.empty() || before.boxes.front().id != root.id)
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
    // par in preorder, so those of a subtree's pars are one run): looked up before any
    // box is moved out of `before`, whose index views the boxes' ids.
    std::vector<int> linkPar(before.syncs.size());
    for (std::size_t i = 0; i < before.syncs.size(); ++i)
        linkPar[i] = before.find(before.syncs[i].parId);
    if (std::find(linkPar.begin(), linkPar.end(), kNone) != linkPar.end()
        || !std::is_sorted(linkPar.begin(), linkPar.end()))
        return layoutTerm(root, program, owner);
    for (std::size_t k = 0; k < last; ++k) {
        const Node &node = *edit.nodes[k];
        if (before.find(node.id) < 0)
            return layoutTerm(root, program, owner);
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

    m_boxes.reserve(before.boxes.size() + m_measured.size());
    placeAlong(edit, 0, QPointF(0, 0), kNone, before.boxes);

    DiagramLayout layout;
    layout.bounds = QRectF(QPointF(0, 0), edit.sizes.front());
    layout.boxes = std::move(m_boxes);
    layout.index();
    linkAlong(edit, 0, before.syncs, layout);
    addLinkBounds(layout);
    m_measured.clear();
    m_boxes.clear();
    return layout;
}

// The ancestor at depth k: its own box drawn again at its new rect, then its children in
// order, the one on the path recursively (the changed node laid out afresh), the others
// moved out of `before`.
void LayoutEngine::placeAlong(
    EditPath &edit, std::size_t k, QPointF topLeft, int parent, std::vector<NodeBox> &before) {
    const Node &node = *edit.nodes[k];
    const int depth = static_cast<int>(k);
    if (k + 1 == edit.nodes.size()) {
        place(node, 0, topLeft, parent, depth);
        return;
    }
    const int self = static_cast<int>(m_boxes.size());
    m_boxes.emplace_back();
    NodeBox &box = m_boxes.back();
    box.id = node.id;
    box.rect = QRectF(topLeft, edit.sizes[k]);
    box.parent = parent;
    box.depth = depth;
    const std::vector<QPointF> tops = placeParts(node, box, edit.childSizes[k]);
    for (std::size_t i = 0; i < node.children.size(); ++i) {
        if (i == edit.path[k]) {
            placeAlong(edit, k + 1, tops[i], self, before);
            continue;
        }
        EditPath::Kept &kept = edit.kept[k][i];
        kept.by = tops[i] - before[kept.first].rect.topLeft();
        const int offset = static_cast<int>(m_boxes.size()) - static_cast<int>(kept.first);
        for (std::size_t j = kept.first; j < kept.end; ++j) {
            NodeBox &moved = m_boxes.emplace_back(std::move(before[j]));
            moved.parent = j == kept.first ? self : moved.parent + offset;
            if (!kept.by.isNull())
                moved.translate(kept.by);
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
