#pragma once

#include "sim/explorer.h"
#include "simulation/simulation_request.h"
#include "util/result.h"

#include <QObject>
#include <atomic>
#include <memory>
#include <optional>

class QThread;

namespace yalta::simulation {

// What one simulation gave: the execution shown (the run, the witness, or the first
// explored execution) and, when it explored, the search's account.
struct SimulationOutcome {
    std::shared_ptr<lang::Program> program; // the copy it ran, which the chart names
    sim::SimulationResult result;
    std::optional<sim::ExploreResult> explored;
};

// Runs one simulation (a run, or an exploration within its budget) in a worker thread,
// so that a long search does not freeze the window. The request is moved into the
// thread, which alone touches it until it ends; finished() is emitted in the job's own
// (GUI) thread, after which outcome() holds the result. cancel() asks an exploration to
// stop before its next execution. Owned by the Simulation view; destroying a running job
// cancels it and waits for the thread.
class SimulationJob : public QObject {
    Q_OBJECT

public:
    explicit SimulationJob(QObject *parent = nullptr);
    ~SimulationJob() override;

    // False when a simulation is already running.
    bool start(SimulationRequest request);
    void cancel();
    bool isRunning() const { return m_thread != nullptr; }
    // The last finished simulation's outcome, or its error (a script line's, the world's).
    const std::optional<Result<SimulationOutcome>> &outcome() const { return m_outcome; }

signals:
    void finished();

private:
    void threadEnded();

    QThread *m_thread = nullptr;
    std::atomic<bool> m_cancel{false};
    // Written by the worker thread only while it runs, read here only once it has ended.
    std::shared_ptr<std::optional<Result<SimulationOutcome>>> m_pending;
    std::optional<Result<SimulationOutcome>> m_outcome;
};

} // namespace yalta::simulation
