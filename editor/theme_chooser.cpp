#include "editor/theme_chooser.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QMenu>
#include <QSettings>

namespace yalta::editor {

namespace {

const QString kKey = QStringLiteral("view/theme");

QString themeName(ThemeChooser::Theme theme) {
    switch (theme) {
    case ThemeChooser::Theme::Light:
        return QStringLiteral("light");
    case ThemeChooser::Theme::Dark:
        return QStringLiteral("dark");
    case ThemeChooser::Theme::System:
        break;
    }
    return QStringLiteral("system");
}

} // namespace

ThemeChooser::ThemeChooser(QString organization, QString application, QWidget *parent)
    : QObject(parent)
    , m_organization(std::move(organization))
    , m_application(std::move(application))
    , m_menu(new QMenu(tr("&Theme"), parent))
    , m_group(new QActionGroup(this))
    , m_systemPalette(QApplication::palette()) {
    m_menu->setObjectName(QStringLiteral("themeMenu"));
    m_menu->menuAction()->setStatusTip(tr("Choose the window's colours"));
    const struct {
        Theme theme;
        QString label;
        QString tip;
    } entries[] = {
        {Theme::System, tr("&System"), tr("The colours the desktop gives")},
        {Theme::Light, tr("&Light"), tr("Dark text on light backgrounds")},
        {Theme::Dark, tr("&Dark"), tr("Light text on dark backgrounds")},
    };
    for (const auto &entry : entries) {
        QAction *action = m_menu->addAction(entry.label);
        action->setObjectName(themeName(entry.theme) + QStringLiteral("ThemeAction"));
        action->setCheckable(true);
        action->setChecked(entry.theme == m_theme);
        action->setStatusTip(entry.tip);
        action->setToolTip(entry.tip);
        m_group->addAction(action);
        const Theme theme = entry.theme;
        connect(action, &QAction::triggered, this, [this, theme] { setTheme(theme); });
    }
}

void ThemeChooser::setTheme(Theme theme) {
    m_theme = theme;
    QApplication::setPalette(theme == Theme::Light  ? lightPalette()
                             : theme == Theme::Dark ? darkPalette()
                                                    : m_systemPalette);
    for (QAction *action : m_group->actions())
        if (action->objectName() == themeName(theme) + QStringLiteral("ThemeAction"))
            action->setChecked(true);
    QSettings(m_organization, m_application).setValue(kKey, themeName(theme));
}

void ThemeChooser::restore() {
    const QString kept = QSettings(m_organization, m_application).value(kKey).toString();
    for (Theme theme : {Theme::System, Theme::Light, Theme::Dark})
        if (kept == themeName(theme)) {
            setTheme(theme);
            return;
        }
    setTheme(Theme::System);
}

QPalette ThemeChooser::lightPalette() {
    QPalette palette(QColor(0xef, 0xef, 0xef));
    palette.setColor(QPalette::Base, Qt::white);
    palette.setColor(QPalette::AlternateBase, QColor(0xf5, 0xf5, 0xf5));
    palette.setColor(QPalette::Text, QColor(0x1e, 0x1e, 0x1e));
    palette.setColor(QPalette::WindowText, QColor(0x1e, 0x1e, 0x1e));
    palette.setColor(QPalette::ButtonText, QColor(0x1e, 0x1e, 0x1e));
    palette.setColor(QPalette::ToolTipBase, QColor(0xff, 0xf8, 0xdc));
    palette.setColor(QPalette::ToolTipText, QColor(0x1e, 0x1e, 0x1e));
    palette.setColor(QPalette::Highlight, QColor(0x1a, 0x73, 0xe8));
    palette.setColor(QPalette::HighlightedText, Qt::white);
    palette.setColor(QPalette::Link, QColor(0x1a, 0x5f, 0xc8));
    return palette;
}

QPalette ThemeChooser::darkPalette() {
    const QColor window(0x2b, 0x2d, 0x30), base(0x1e, 0x1f, 0x22), text(0xdf, 0xe1, 0xe5);
    QPalette palette(window);
    palette.setColor(QPalette::Window, window);
    palette.setColor(QPalette::WindowText, text);
    palette.setColor(QPalette::Base, base);
    palette.setColor(QPalette::AlternateBase, window);
    palette.setColor(QPalette::Text, text);
    palette.setColor(QPalette::Button, QColor(0x3c, 0x3f, 0x41));
    palette.setColor(QPalette::ButtonText, text);
    palette.setColor(QPalette::BrightText, QColor(0xff, 0x6b, 0x6b));
    palette.setColor(QPalette::ToolTipBase, QColor(0x3c, 0x3f, 0x41));
    palette.setColor(QPalette::ToolTipText, text);
    palette.setColor(QPalette::PlaceholderText, QColor(0x8c, 0x90, 0x96));
    palette.setColor(QPalette::Highlight, QColor(0x35, 0x74, 0xf0));
    palette.setColor(QPalette::HighlightedText, Qt::white);
    palette.setColor(QPalette::Link, QColor(0x6c, 0xa7, 0xff));
    for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        palette.setColor(QPalette::Disabled, role, QColor(0x7a, 0x7e, 0x85));
    return palette;
}

} // namespace yalta::editor
