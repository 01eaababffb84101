#pragma once

#include <QObject>
#include <QString>

class QAction;
class QToolBar;
class QWidget;

namespace yalta::editor {

namespace diagram {
class DiagramScene;
class DiagramView;
} // namespace diagram

// The view actions of one diagram (the main plan's, or a class body's tab): fit to the
// window (Ctrl+0), zoom in and out, and export as an SVG or PNG picture. The shortcuts
// act where the widget given has the focus, so that each tab zooms its own diagram. The
// scene and view must outlive them.
class DiagramViewActions : public QObject {
    Q_OBJECT

public:
    DiagramViewActions(diagram::DiagramScene *scene, diagram::DiagramView *view, QWidget *owner);

    QAction *fitAction() const { return m_fit; }
    QAction *zoomInAction() const { return m_zoomIn; }
    QAction *zoomOutAction() const { return m_zoomOut; }
    QAction *exportAction() const { return m_export; }
    // A tool bar holding the four actions, for the owner to lay out.
    QToolBar *makeToolBar(QWidget *parent) const;

    // The name proposed by the export dialog, without suffix.
    void setExportBaseName(const QString &name) { m_exportBaseName = name; }
    // Writes the diagram to path, SVG or PNG after its suffix; the error says why not.
    bool exportTo(const QString &path, QString *error = nullptr);

private:
    void exportInteractively();

    diagram::DiagramScene *m_scene;
    diagram::DiagramView *m_view;
    QWidget *m_owner;
    QAction *m_fit;
    QAction *m_zoomIn;
    QAction *m_zoomOut;
    QAction *m_export;
    QString m_exportBaseName;
};

} // namespace yalta::editor
