#pragma once

#include "editor/document_change.h"
#include "editor/node_search_box.h"

#include <QWidget>
#include <optional>

class QAction;

namespace yalta::editor {

class DiagramViewActions;
class PlanDocument;

namespace diagram {
class DiagramScene;
class DiagramView;
class MinimapWidget;
} // namespace diagram

// The document's diagram with its tool bar (fit, zoom in and out, export as SVG or PNG,
// a search box that finds nodes by name, class or parameter value), and a minimap in the
// view's corner whenever the view shows only part of the plan.
// It lays the plan out again whenever the document changes and its syntax is OK; a text
// that does not parse leaves the last good diagram in place. After an edit of the main
// plan's term only the changed subtree is laid out again (DiagramScene::showEditedPlan).
// The document must outlive it.
class DiagramPane : public QWidget {
    Q_OBJECT

public:
    explicit DiagramPane(PlanDocument *document, QWidget *parent = nullptr);

    diagram::DiagramScene *scene() const { return m_scene; }
    diagram::DiagramView *view() const { return m_view; }
    DiagramViewActions *viewActions() const { return m_viewActions; }
    NodeSearchBox *searchEdit() const { return m_search; }
    diagram::MinimapWidget *minimap() const { return m_minimap; }

    // Selects the nodes findNodes() finds and brings the first into view; how many.
    int search(const QString &query);

    // Writes the diagram to path, SVG or PNG after its suffix; the error says why not.
    bool exportTo(const QString &path, QString *error = nullptr);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void noteChange(const DocumentChange &change);
    void reload();
    void placeMinimap();

    PlanDocument *m_document;
    diagram::DiagramScene *m_scene;
    diagram::DiagramView *m_view;
    DiagramViewActions *m_viewActions = nullptr;
    NodeSearchBox *m_search;
    diagram::MinimapWidget *m_minimap;
    QString m_shownFile; // the file whose diagram is shown: a new file is fitted
    // What changed since the diagram was last laid out: one term edit can be laid out from
    // the diagram shown; anything more (edits while the text did not parse) is Whole.
    std::optional<DocumentChange> m_unshown;
};

} // namespace yalta::editor
