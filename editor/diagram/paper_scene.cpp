#include "editor/diagram/paper_scene.h"

#include <QEvent>
#include <QPalette>

namespace yalta::editor::diagram {

PaperScene::PaperScene(QObject *parent)
    : QGraphicsScene(parent)
    , m_darkPalette(isDark(palette())) {}

bool PaperScene::isDark(const QPalette &palette) {
    return palette.color(QPalette::Base).lightness() < 128;
}

void PaperScene::setOnPaper(bool onPaper) {
    follow(m_darkPalette, onPaper);
}

void PaperScene::follow(bool darkPalette, bool onPaper) {
    const bool wasDark = dark();
    m_darkPalette = darkPalette;
    m_onPaper = onPaper;
    if (dark() != wasDark)
        applyColours();
}

// QApplication::setPalette() reaches every scene (ApplicationPaletteChange), which
// resolves its own palette from it (PaletteChange): either says the theme changed.
bool PaperScene::event(QEvent *event) {
    const bool handled = QGraphicsScene::event(event);
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::ApplicationPaletteChange)
        follow(isDark(palette()), m_onPaper);
    return handled;
}

} // namespace yalta::editor::diagram
