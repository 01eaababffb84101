#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;
class QWidget;

namespace yalta::editor {

// File ▸ Open Recent: the plans opened or saved last, most recent first, at most
// kMaximum, kept in QSettings (organization, application) under `recentFiles`. The menu
// is rebuilt each time it is about to show (aboutToShow()); choosing an entry emits
// openRequested(), and the window decides (a file that no longer exists is removed with remove()).
class RecentFiles : public QObject {
    Q_OBJECT

public:
    static constexpr int kMaximum = 10;

    RecentFiles(QString organization, QString application, QWidget *parent);

    QStringList files() const;
    // Puts path (made absolute) first.
    void add(const QString &path);
    void remove(const QString &path);
    void clear();

    QMenu *menu() const { return m_menu; }

signals:
    void openRequested(const QString &path);

private:
    void store(const QStringList &files);
    void rebuildMenu();

    QString m_organization;
    QString m_application;
    QMenu *m_menu;
};

} // namespace yalta::editor
