#pragma once

#include "util/result.h"

#include <QObject>
#include <string>

namespace yalta::editor {
class PlanDocument;
}
namespace yalta::editor::diagram {
class DiagramScene;
}

namespace yalta::monitor {

class RunSession;
class StatusOverlay;

// "Edit running plan" (gui.md §3, semantics.md §9). While it is on, the run is paused and
// the document is edited with the editor's own commands and panels; every node that has
// left pending is greyed on the diagram: it is locked, and an edit that touches it is
// refused at Apply with the node and its status. Apply turns the document's edits into
// the one online modification they amount to (the smallest subtree holding them) and has
// the controller verify and apply it; Cancel gives the document the running plan back.
class OnlineEdit : public QObject {
    Q_OBJECT

public:
    OnlineEdit(RunSession *session,
               editor::PlanDocument *document,
               editor::diagram::DiagramScene *scene,
               StatusOverlay *overlay,
               QObject *parent = nullptr);

    void begin();
    bool active() const { return m_active; }
    // Applied: what changed, "node 0.2 replaced" (or that nothing did); the edit mode ends.
    // Refused: why, the edit mode goes on so that the user can correct the edit.
    Result<std::string> apply();
    void cancel();

signals:
    void activeChanged(bool active);

private:
    // After each re-layout of the edited document: statuses back on, locked nodes greyed.
    void showLocks();
    void finish();

    RunSession *m_session;
    editor::PlanDocument *m_document;
    editor::diagram::DiagramScene *m_scene;
    StatusOverlay *m_overlay;
    bool m_active = false;
};

} // namespace yalta::monitor
