#include "monitor/world_view.h"

#include "monitor/world_canvas.h"

namespace yalta::monitor {

WorldView::WorldView(RunSession *session, QWidget *parent)
    : QDockWidget(tr("World"), parent)
    , m_canvas(new WorldCanvas(session, this)) {
    setObjectName(QStringLiteral("worldDock"));
    m_canvas->setObjectName(QStringLiteral("worldCanvas"));
    setWidget(m_canvas);
}

} // namespace yalta::monitor
