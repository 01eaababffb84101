#include "monitor/run_environment.h"

#include <QFileInfo>
#include <QSettings>

namespace yalta::monitor {

RunEnvironment RunEnvironment::load(const QString &organization, const QString &application) {
    QSettings settings(organization, application);
    RunEnvironment e;
    const QString kind = settings.value(QStringLiteral("run/environment")).toString();
    e.kind = kind == QLatin1String("robot")    ? Kind::Robot
             : kind == QLatin1String("script") ? Kind::Script
                                               : Kind::World;
    e.worldFile = settings.value(QStringLiteral("run/worldFile")).toString();
    e.scriptFile = settings.value(QStringLiteral("run/scriptFile")).toString();
    e.robotUrl = settings.value(QStringLiteral("run/robotUrl"), e.robotUrl).toString();
    e.bridgeFile = settings.value(QStringLiteral("run/bridgeFile")).toString();
    return e;
}

void RunEnvironment::save(const QString &organization, const QString &application) const {
    QSettings settings(organization, application);
    settings.setValue(QStringLiteral("run/environment"),
                      kind == Kind::Robot    ? QStringLiteral("robot")
                      : kind == Kind::Script ? QStringLiteral("script")
                                             : QStringLiteral("world"));
    settings.setValue(QStringLiteral("run/worldFile"), worldFile);
    settings.setValue(QStringLiteral("run/scriptFile"), scriptFile);
    settings.setValue(QStringLiteral("run/robotUrl"), robotUrl);
    settings.setValue(QStringLiteral("run/bridgeFile"), bridgeFile);
}

QString RunEnvironment::summary() const {
    const QString world = worldFile.isEmpty() ? QStringLiteral("the embedded world")
                                              : QFileInfo(worldFile).fileName();
    switch (kind) {
    case Kind::Robot:
        return QStringLiteral("the robot at %1 (%2)")
            .arg(robotUrl, QFileInfo(bridgeFile).fileName());
    case Kind::Script:
        return QStringLiteral("%1 with the script %2").arg(world, QFileInfo(scriptFile).fileName());
    case Kind::World:
        break;
    }
    return world;
}

} // namespace yalta::monitor
