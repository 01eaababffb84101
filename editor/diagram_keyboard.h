#pragma once

#include "editor/diagram/box_navigation.h"

#include <QObject>
#include <string>

class QAction;
class QGraphicsView;

namespace yalta::editor {

class PlanDocument;

namespace diagram {
class DiagramScene;
}

// The diagram's keyboard (gui.md §2, §5): the arrow keys select the neighbouring box
// (diagram::neighbourBox) and bring it into view; Alt+Up and Alt+Down move the selected
// instruction one place up or down in its sequence, Alt+Left and Alt+Right the selected
// branch among its par's, cond's or alt's, one undo step each, the selection following it. The
// document must outlive it.
class DiagramKeyboard : public QObject {
    Q_OBJECT

public:
    DiagramKeyboard(PlanDocument *document,
                    diagram::DiagramScene *scene,
                    QGraphicsView *view,
                    QObject *parent = nullptr);

    QAction *moveUpAction() const { return m_moveUp; }
    QAction *moveDownAction() const { return m_moveDown; }
    QAction *moveBranchLeftAction() const { return m_branchLeft; }
    QAction *moveBranchRightAction() const { return m_branchRight; }

    // The diagram the keys and actions act on from now on (the main plan's, or a composite
    // class body's tab); both must outlive the keyboard or be replaced.
    void setDiagram(diagram::DiagramScene *scene, QGraphicsView *view);

    // Moves the selected instruction by one place (-1 up, +1 down); false at the end of its
    // sequence, or when no single instruction is selected.
    bool moveSelection(int step);
    // Moves the selected branch of a par, cond or alt by one place (-1 left, +1 right; a
    // cond's guard goes with it); false at the end, or when no single branch is selected.
    bool moveBranch(int step);
    // Selects the neighbouring box that way; with nothing selected, the plan's first box.
    // False when there is none.
    bool navigate(diagram::Direction direction);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    std::string selectedInstruction() const;
    std::string selectedBranch() const;
    void updateEnabled();

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    QGraphicsView *m_view;
    QAction *m_moveUp;
    QAction *m_moveDown;
    QAction *m_branchLeft;
    QAction *m_branchRight;
};

} // namespace yalta::editor
