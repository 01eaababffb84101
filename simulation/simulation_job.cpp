#include "simulation/simulation_job.h"

#include <QThread>

namespace yalta::simulation {

namespace {

Result<SimulationOutcome> simulate(SimulationRequest request, const std::atomic<bool> &cancel) {
    sim::Simulator simulator(request.program, std::move(request.world), std::move(request.script),
                             request.options);
    SimulationOutcome outcome;
    outcome.program = request.program;
    if (request.explore) {
        Result<sim::ExploreResult> search =
            sim::Explorer(simulator, request.budget, &cancel).explore();
        if (!search)
            return Result<SimulationOutcome>::failure(search.error());
        outcome.explored = std::move(search).value();
        outcome.result = outcome.explored->shown.result;
    } else {
        Result<sim::Execution> run = simulator.run();
        if (!run)
            return Result<SimulationOutcome>::failure(run.error());
        outcome.result = std::move(run).value().result;
    }
    return Result<SimulationOutcome>::success(std::move(outcome));
}

} // namespace

SimulationJob::SimulationJob(QObject *parent)
    : QObject(parent) {}

SimulationJob::~SimulationJob() {
    if (m_thread) {
        m_cancel = true;
        m_thread->wait();
        delete m_thread;
    }
}

bool SimulationJob::start(SimulationRequest request) {
    if (m_thread)
        return false;
    m_cancel = false;
    auto pending = std::make_shared<std::optional<Result<SimulationOutcome>>>();
    m_pending = pending;
    m_thread = QThread::create([pending, request = std::move(request), this]() mutable {
        *pending = simulate(std::move(request), m_cancel);
    });
    // QThread::finished comes from the worker thread: queued to this object's thread.
    connect(m_thread, &QThread::finished, this, &SimulationJob::threadEnded, Qt::QueuedConnection);
    // The simulator walks the plan term recursively, as deep as it nests (up to 10,000
    // levels): the stack the CLI gives it (util/large_stack.h), reserved, not used.
    m_thread->setStackSize(std::size_t{1} << 29);
    m_thread->start();
    return true;
}

void SimulationJob::cancel() {
    m_cancel = true;
}

void SimulationJob::threadEnded() {
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_outcome = std::move(*m_pending);
    m_pending.reset();
    emit finished();
}

} // namespace yalta::simulation
