#pragma once

#include <QString>

namespace yalta::monitor {

// What Run mode runs the plan against (Run ▸ Environment, remembered in the studio's
// settings): the simulated world (the embedded one, or a world file), the simulated
// world with an environment script, or a ROS 2 robot through rosbridge (its URL and
// bridge file, docs/bridge.md).
struct RunEnvironment {
    enum class Kind { World, Script, Robot };
    Kind kind = Kind::World;
    QString worldFile; // "" for the embedded world
    QString scriptFile;
    QString robotUrl = QStringLiteral("ws://localhost:9090");
    QString bridgeFile;

    // From the studio's settings (organization, application), the defaults when unset.
    static RunEnvironment load(const QString &organization, const QString &application);
    void save(const QString &organization, const QString &application) const;
    // In words, for the Run menu's status tip and the tool bar: "robot ws://...".
    QString summary() const;
};

} // namespace yalta::monitor
