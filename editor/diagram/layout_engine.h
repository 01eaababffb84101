#pragma once

#include "editor/diagram/diagram_layout.h"
#include "editor/diagram/text_measure.h"
#include "lang/program.h"

#include <QSizeF>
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
class LayoutEngine {
public:
    explicit LayoutEngine(const TextMeasure &measure);

    // The program's main plan; an empty layout when it has none.
    DiagramLayout layoutPlan(const lang::Program &program);
    // A plan term of the program: the main plan's body (owner null) or a composite class's
    // body (owner that class, whose local instances and syncs it names).
    DiagramLayout
    layoutTerm(const lang::Node &root, const lang::Program &program, const lang::ClassDecl *owner);

private:
    // The size of a node's subtree and how many nodes it holds, in preorder.
    struct Measured {
        QSizeF size;
        int count = 1;
    };

    int measure(const lang::Node &node);
    void place(const lang::Node &node, int index, QPointF topLeft, int parent, int depth);
    void placeChoice(const lang::Node &node, int index, NodeBox &box, int self, int depth);
    void addSyncLinks(const lang::Node &node, DiagramLayout &layout) const;
    static void routeAroundBoxes(SyncLink &link, const DiagramLayout &layout, int par);

    QSizeF measureChoice(const lang::Node &node, int index);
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
};

} // namespace yalta::editor::diagram
