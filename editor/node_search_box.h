#pragma once

#include <QLineEdit>

namespace yalta::editor {

class PlanDocument;

namespace diagram {
class DiagramScene;
class DiagramView;
} // namespace diagram

// A diagram's search box (gui.md §2): Enter selects the nodes findNodes() finds in the
// term the scene shows (the main plan, or a class body) and brings the first into view;
// Ctrl+F where the owner has the focus goes to it. The document, scene and view must
// outlive it.
class NodeSearchBox : public QLineEdit {
    Q_OBJECT

public:
    NodeSearchBox(PlanDocument *document,
                  diagram::DiagramScene *scene,
                  diagram::DiagramView *view,
                  QWidget *owner);

    // Selects what a search for query finds; how many.
    int search(const QString &query);

private:
    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    diagram::DiagramView *m_view;
};

} // namespace yalta::editor
