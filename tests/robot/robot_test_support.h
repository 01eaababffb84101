#pragma once

#include "control/embedded_run.h"
#include "kb/world_file.h"
#include "robot/bridge_file.h"
#include "world/primitive_call.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <functional>
#include <string>

namespace yalta::robot::test {

// Runs the event loop until `done` holds or the timeout passes (no sleep): true if done.
inline bool waitUntil(const std::function<bool()> &done, int timeoutMs = 3000) {
    QDeadlineTimer deadline(timeoutMs);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 10);
    }
    return true;
}

inline kb::WorldFile defaultWorld() {
    return std::move(kb::readWorldFile(control::defaultWorldText())).value();
}

// The example bridge of the two-arm cell (plans/connecteurs.bridge.json), changed by
// `edit` (a shorter timeout for a test).
inline BridgeFile exampleBridge() {
    Result<BridgeFile> bridge =
        readBridgeFile(std::string(YALTA_SOURCE_DIR) + "/plans/connecteurs.bridge.json");
    return std::move(bridge).value();
}

inline world::PrimitiveCall
moveCall(const std::string &action, const std::string &arm, expr::Vec3 target) {
    return {action, "move", {{"effector", arm}, {"target", target}}, 0.0};
}

} // namespace yalta::robot::test
