#pragma once

#include "editor/diagram/diagram_layout.h"
#include "editor/diagram/diagram_style.h"
#include "editor/diagram/paper_scene.h"
#include "lang/program.h"

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace yalta::editor::diagram {

class NodeItem;
class SyncItem;

// The diagram of one plan term as a QGraphicsScene: one NodeItem per node of the term,
// found by its stable id, and one SyncItem per synchronisation rule drawn. Shared by the
// editor and the monitor: the monitor calls showPlan() once, then setStatus() as the
// interpreter reports; the editor calls showPlan() after every edit. A new layout
// replaces every item but keeps the selection (by id) and the statuses (by id). On screen
// it takes the theme's colours, on paper for exports (PaperScene).
class DiagramScene : public PaperScene {
    Q_OBJECT

public:
    explicit DiagramScene(QObject *parent = nullptr);
    ~DiagramScene() override;

    // The program's main plan (none: an empty scene).
    void showPlan(const lang::Program &program);
    // The main plan again after an edit that changed only the subtree at changedId
    // (DocumentChange::nodeId), the scene showing the plan before it: only that subtree
    // is laid out again, the rest moved (LayoutEngine::relayout); the same scene as
    // showPlan() would make.
    void showEditedPlan(const lang::Program &program, const std::string &changedId);
    // A composite class's body, named after the class's local instances and syncs.
    void
    showTerm(const lang::Node &root, const lang::Program &program, const lang::ClassDecl *owner);

    const DiagramLayout &diagramLayout() const { return m_layout; }
    // How many boxes the last layout drew anew; the others it moved (showEditedPlan).
    std::size_t boxesDrawn() const { return m_boxesDrawn; }
    // The id of the term's root seq ("0", or "CLASS:0" for a class body); empty when the
    // scene shows no term.
    std::string rootId() const;
    const DiagramStyle &style() const { return m_style; }

    // The item of a node, or null when the term has no such node.
    NodeItem *nodeItem(const std::string &id) const;
    const std::vector<NodeItem *> &nodeItems() const { return m_nodeItems; }
    const std::vector<SyncItem *> &syncItems() const { return m_syncItems; }

    // Shows a run status on a node (semantics.md §7); false when there is no such node.
    bool setStatus(const std::string &id, std::optional<exec::NodeStatus> status);
    void clearStatuses();

    // The ids of the selected nodes, in preorder; and selecting by id.
    std::vector<std::string> selectedIds() const;
    void selectIds(const std::vector<std::string> &ids);

protected:
    void helpEvent(QGraphicsSceneHelpEvent *event) override;
    void applyColours() override;

private:
    void showLayout(DiagramLayout layout);
    void forgetItems();

    DiagramStyle m_style;
    DiagramLayout m_layout;
    std::size_t m_boxesDrawn = 0;
    std::vector<NodeItem *> m_nodeItems; // in the layout's preorder
    std::vector<SyncItem *> m_syncItems;
    // Keys view the ids held by the items' boxes; rebuilt whenever those change.
    std::unordered_map<std::string_view, NodeItem *> m_byId;
};

} // namespace yalta::editor::diagram
