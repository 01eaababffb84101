#pragma once

#include <QObject>
#include <QPalette>
#include <QString>

class QActionGroup;
class QMenu;
class QWidget;

namespace yalta::editor {

// View ▸ Theme: System (the palette the application started with), Light or Dark, as
// Fusion palettes (Qt 6.4 cannot ask the platform for its colour scheme, DESIGN.md §4).
// The choice is applied to the whole application and kept in QSettings (organization,
// application) under `view/theme`; restore() applies the one kept. The diagram and the
// Simulation chart follow the palette on screen and keep their light paper colours in
// exports, so that plans print and export alike in every theme (diagram/paper_scene.h).
class ThemeChooser : public QObject {
    Q_OBJECT

public:
    enum class Theme { System, Light, Dark };

    ThemeChooser(QString organization, QString application, QWidget *parent);

    QMenu *menu() const { return m_menu; }
    Theme theme() const { return m_theme; }
    void setTheme(Theme theme);
    // Applies the theme kept in the settings (System when none is).
    void restore();

    static QPalette lightPalette();
    static QPalette darkPalette();

private:
    QString m_organization;
    QString m_application;
    QMenu *m_menu;
    QActionGroup *m_group;
    QPalette m_systemPalette;
    Theme m_theme = Theme::System;
};

} // namespace yalta::editor
