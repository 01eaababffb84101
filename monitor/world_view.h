#pragma once

#include <QDockWidget>

namespace yalta::monitor {

class RunSession;
class WorldCanvas;

// The world view of Run mode (gui.md §3): a dock around the workcell's canvas.
class WorldView : public QDockWidget {
    Q_OBJECT

public:
    explicit WorldView(RunSession *session, QWidget *parent = nullptr);

    WorldCanvas *canvas() const { return m_canvas; }

private:
    WorldCanvas *m_canvas;
};

} // namespace yalta::monitor
