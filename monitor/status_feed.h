#pragma once

#include "exec/node_status.h"

#include <QObject>
#include <QString>
#include <string>

namespace yalta::lang {
struct Program;
}

namespace yalta::monitor {

// Where the diagrams of Run mode get the nodes' statuses from: a live run (RunSession)
// or the replay of a recorded one (ReplaySession). The status overlay and the composite
// windows listen to it and need nothing else, so both look the same to the operator.
class StatusFeed : public QObject {
    Q_OBJECT

public:
    using QObject::QObject;

    virtual const lang::Program &program() const = 0;
    // The status and loop count of a run-time id now, for a diagram that opens late.
    virtual exec::NodeStatus nodeStatus(const std::string &runId) const = 0;
    virtual int nodeIterations(const std::string &runId) const = 0;

signals:
    void nodeStatusChanged(const QString &nodeId, yalta::exec::NodeStatus status);
    void nodeIteration(const QString &nodeId, int iteration);
};

} // namespace yalta::monitor
