#pragma once

#include <QGraphicsScene>

namespace yalta::editor::diagram {

// A scene shown in the application's colours and exported on paper (docs/decisions.md,
// issue 18). On screen it follows the application palette: dark() holds while the
// palette is a dark one (View ▸ Theme ▸ Dark, or a dark desktop under System). For an
// export (diagram_export.h) it is put on paper, dark ink on light paper whatever the
// theme, so that a plan or a chart prints and exports alike. Subclasses (the diagram, the
// simulation chart) restyle in applyColours(), called when dark() changes; their
// constructors call it once themselves.
class PaperScene : public QGraphicsScene {
    Q_OBJECT

public:
    explicit PaperScene(QObject *parent = nullptr);

    // Drawn in dark colours: a dark palette, and not on paper.
    bool dark() const { return m_darkPalette && !m_onPaper; }
    bool onPaper() const { return m_onPaper; }
    void setOnPaper(bool onPaper);

    // A palette with a dark base (its text areas are dark).
    static bool isDark(const QPalette &palette);

protected:
    bool event(QEvent *event) override;
    virtual void applyColours() = 0;

private:
    void follow(bool darkPalette, bool onPaper);

    bool m_darkPalette;
    bool m_onPaper = false;
};

} // namespace yalta::editor::diagram
