#include "editor/recent_files.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace yalta::editor {

namespace {

const QString kKey = QStringLiteral("recentFiles");

} // namespace

RecentFiles::RecentFiles(QString organization, QString application, QWidget *parent)
    : QObject(parent)
    , m_organization(std::move(organization))
    , m_application(std::move(application))
    , m_menu(new QMenu(tr("Open &Recent"), parent)) {
    m_menu->setObjectName(QStringLiteral("recentFilesMenu"));
    m_menu->setToolTipsVisible(true);
    m_menu->menuAction()->setStatusTip(tr("Open one of the plans opened last"));
    connect(m_menu, &QMenu::aboutToShow, this, &RecentFiles::rebuildMenu);
}

QStringList RecentFiles::files() const {
    QStringList files =
        QSettings(m_organization, m_application).value(kKey).toStringList().mid(0, kMaximum);
    files.removeAll(QString());
    return files;
}

void RecentFiles::add(const QString &path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(absolute);
    list.prepend(absolute);
    store(list.mid(0, kMaximum));
}

void RecentFiles::remove(const QString &path) {
    QStringList list = files();
    list.removeAll(QFileInfo(path).absoluteFilePath());
    store(list);
}

void RecentFiles::clear() {
    store({});
}

void RecentFiles::store(const QStringList &files) {
    // The menu is rebuilt when it next shows, not here: this may run from one of its
    // actions' triggered(), which the rebuild would delete.
    QSettings(m_organization, m_application).setValue(kKey, files);
}

void RecentFiles::rebuildMenu() {
    m_menu->clear();
    const QStringList list = files();
    for (int i = 0; i < list.size(); ++i) {
        const QString &path = list.at(i);
        // &1 ... &9, then 1&0: each entry has a mnemonic.
        const QString label =
            i < 9 ? QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName())
                  : QStringLiteral("1&0 %1").arg(QFileInfo(path).fileName());
        QAction *action = m_menu->addAction(label);
        action->setData(path);
        action->setToolTip(QDir::toNativeSeparators(path));
        action->setStatusTip(QDir::toNativeSeparators(path));
        connect(action, &QAction::triggered, this, [this, path] { emit openRequested(path); });
    }
    m_menu->addSeparator();
    QAction *clearAction = m_menu->addAction(tr("&Clear List"), this, &RecentFiles::clear);
    clearAction->setObjectName(QStringLiteral("clearRecentAction"));
    clearAction->setStatusTip(tr("Forget the plans opened last"));
    clearAction->setEnabled(!list.isEmpty());
}

} // namespace yalta::editor
