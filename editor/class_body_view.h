#pragma once

#include <QString>
#include <QWidget>

namespace yalta::editor {

class DiagnosticBadges;
class DiagramViewActions;
class PlanDocument;

namespace diagram {
class DiagramScene;
class DiagramView;
} // namespace diagram

// A composite class's body in its own tab: the plan's diagram (editor/diagram) of the
// body, its nodes named "CLASS:PATH" (commands/node_path.h) so that the palette, the
// properties, the clipboard and the keyboard hand its selection to the same commands as
// the main plan's (DiagramTabs makes it the active diagram). It lays the body out again
// whenever the document changes. The edits themselves live in the document, so closing
// the tab loses nothing.
class ClassBodyView : public QWidget {
    Q_OBJECT

public:
    ClassBodyView(PlanDocument *document, const QString &className, QWidget *parent = nullptr);

    const QString &className() const { return m_className; }
    diagram::DiagramScene *scene() const { return m_scene; }
    diagram::DiagramView *view() const { return m_view; }
    // Fit, zoom and export of this body's diagram, on the tab's tool bar.
    DiagramViewActions *viewActions() const { return m_viewActions; }
    // The badges of the diagnostics that belong to the body's nodes.
    DiagnosticBadges *diagnosticBadges() const { return m_badges; }

    // The class still exists, is composite and has a body.
    bool hasBody() const;

private:
    void reload();

    PlanDocument *m_document;
    QString m_className;
    diagram::DiagramScene *m_scene;
    diagram::DiagramView *m_view;
    DiagramViewActions *m_viewActions;
    DiagnosticBadges *m_badges = nullptr;
    bool m_fitted = false;
};

} // namespace yalta::editor
