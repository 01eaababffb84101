#pragma once

#include "editor/diagram/diagram_layout.h"
#include "editor/diagram/text_measure.h"
#include "lang/program.h"

#include <QSizeF>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::editor::diagram {

// Lays a plan term out top to bottom (gui.md §1): a seq is a column joined by arrows; a
// par a fork bar, its branches side by side and a join bar; a cond and an alt a fork
// whose branches carry their condition or number; a tq a frame with a loop-back arrow; an
// action, a react and a nothing a box. No Qt item is made here: the result is plain data,
// a pure function of the term, the declarations it names and the text measure, so that
// it can be tested and timed alone. Two passes: sizes bottom-up, then places top-down.
// After an edit, relayout() lays out the changed subtree alone and moves the rest
// (layout_relayout.cpp): a node's size depends only on its children's sizes, and its
// drawing only on its rect and its children's sizes, so an untouched subtree keeps its
// drawing, translated.
class LayoutEngine {
public:
    explicit LayoutEngine(const TextMeasure &measure);

    // The program's main plan; an empty layout when it has none.
    DiagramLayout layoutPlan(const lang::Program &program);
    // A plan term of the program: the main plan's body (owner null) or a composite class's
    // body (owner that class, whose local instances and syncs it names).
    DiagramLayout
    layoutTerm(const lang::Node &root, const lang::Program &program, const lang::ClassDecl *owner);
    // The layout of the term at root after an edit that changed only the subtree at
    // changedId (the same node before and after: DocumentChange::nodeId), made from
    // `before`, the layout of that term before the edit: the changed subtree is laid out
    // anew, its ancestors are sized again from their children's sizes, and every other
    // subtree keeps its boxes, moved by the amount the change displaced it. Equal to
    // layoutTerm(root, program, owner); when `before` is not a layout of this term (no
    // such id, another root), that is what it returns.
    DiagramLayout relayout(DiagramLayout before,
                           const lang::Node &root,
                           const lang::Program &program,
                           const lang::ClassDecl *owner,
                           const std::string &changedId);
    // How many boxes the last layout drew anew (measured and placed, or an ancestor's
    // own parts drawn again); the others it moved. For the tests and the benchmark.
    std::size_t boxesDrawn() const { return m_drawn; }

private:
    // The size of a node's subtree and how many nodes it holds, in preorder.
    struct Measured {
        QSizeF size;
        int count = 1;
    };

    // The path from the root to the changed node and what relayout() keeps of it
    // (layout_relayout.cpp).
    struct EditPath;

    void useDeclarations(const lang::Program &program, const lang::ClassDecl *owner);
    int measure(const lang::Node &node);
    QSizeF sizeOf(const lang::Node &node, const std::vector<QSizeF> &children) const;
    QSizeF measureChoice(const lang::Node &node, const std::vector<QSizeF> &children) const;
    void place(const lang::Node &node, int index, QPointF topLeft, int parent, int depth);
    std::vector<QPointF>
    placeParts(const lang::Node &node, NodeBox &box, const std::vector<QSizeF> &children) const;
    std::vector<QPointF>
    placeChoice(const lang::Node &node, NodeBox &box, const std::vector<QSizeF> &children) const;
    void addSyncLinks(const lang::Node &node, DiagramLayout &layout) const;
    void addParLinks(const lang::Node &node, DiagramLayout &layout) const;
    static void addLinkBounds(DiagramLayout &layout);
    static void routeAroundBoxes(SyncLink &link, const DiagramLayout &layout, int par);

    void placeAlong(EditPath &path, std::vector<NodeBox> &boxes);
    void linkAlong(const EditPath &path, std::size_t k, std::vector<SyncLink> &before,
                   DiagramLayout &layout) const;

    std::vector<QSizeF> childSizes(const lang::Node &node, int index) const;
    std::vector<int> childIndices(const lang::Node &node, int index) const;
    std::string branchCaption(const lang::Node &choice, std::size_t branch) const;
    std::string constructCaption(const lang::Node &node) const;
    double textWidth(const std::string &text, TextRole role) const;
    void describeAction(const lang::Node &act, NodeBox &box) const;

    const TextMeasure &m_measure;
    const lang::Program *m_program = nullptr;
    const lang::ClassDecl *m_owner = nullptr;
    // The declarations by name: Program's finders search linearly, and a large plan asks
    // for thousands of instances.
    std::unordered_map<std::string_view, const lang::ActionDecl *> m_actions;
    std::unordered_map<std::string_view, const lang::ClassDecl *> m_classes;
    std::vector<Measured> m_measured;
    std::vector<NodeBox> m_boxes;
    std::size_t m_drawn = 0;
    int m_base = 0; // the index place() gives its first box (relayout: the changed node's)
};

} // namespace yalta::editor::diagram
