// The controller's backup plans (control.md §2): a `(backup ACTION)` effect runs the
// composite instance ACTION as a plan of its own, beside the main one, with its own
// interpreter. Answers go back to the run that asked; the robot's events and the rules'
// requests to the run that started the action; the script's and the operator's inputs to
// the run that waits for them.
#include "control/backup_program.h"
#include "control/controller.h"

#include <algorithm>

namespace yalta::control {

namespace {

// A backup plan's statuses, its node ids prefixed with its name, for the monitor.
class PrefixedObserver : public exec::InterpreterObserver {
public:
    PrefixedObserver(std::string prefix, exec::InterpreterObserver &target)
        : m_prefix(std::move(prefix))
        , m_target(target) {}

    void statusChanged(const std::string &nodeId, exec::NodeStatus status) override {
        m_target.statusChanged(m_prefix + nodeId, status);
    }
    void loopIteration(const std::string &nodeId, int iteration) override {
        m_target.loopIteration(m_prefix + nodeId, iteration);
    }
    void signalEmitted(const exec::Signal &signal) override { m_target.signalEmitted(signal); }

private:
    std::string m_prefix;
    exec::InterpreterObserver &m_target;
};

std::string backupPrefix(const std::string &backup) {
    return backup + "/";
}

// The kind of waiting node an input answers, as exec::Waiting names it.
const char *waitedAs(exec::SignalKind kind) {
    switch (kind) {
    case exec::SignalKind::Ract:
        return "action";
    case exec::SignalKind::Rcond:
        return "condition";
    case exec::SignalKind::Revent:
        return "event";
    case exec::SignalKind::Ralt:
        return "alt";
    default:
        return nullptr;
    }
}

} // namespace

Subscription Controller::observe(ControllerObserver &observer) {
    return m_observers.subscribe(observer);
}

Subscription Controller::observeInterpreters(exec::InterpreterObserver &observer) {
    return m_interpreterObservers.subscribe(observer);
}

void Controller::connectObservers(PlanRun &run) {
    if (run.backup.empty()) {
        run.observed = run.interpreter->observe(m_interpreterObservers);
        return;
    }
    run.prefixer =
        std::make_unique<PrefixedObserver>(backupPrefix(run.backup), m_interpreterObservers);
    run.observed = run.interpreter->observe(*run.prefixer);
}

bool Controller::completed() const {
    return std::all_of(m_runs.begin(), m_runs.end(),
                       [](const auto &run) { return run->interpreter->completed(); });
}

std::vector<exec::Waiting> Controller::waiting() const {
    std::vector<exec::Waiting> all;
    for (const auto &run : m_runs)
        for (exec::Waiting w : run->interpreter->waiting()) {
            if (!run->backup.empty())
                w.node = backupPrefix(run->backup) + w.node;
            all.push_back(std::move(w));
        }
    return all;
}

std::vector<std::string> Controller::backups() const {
    std::vector<std::string> names;
    for (std::size_t i = 1; i < m_runs.size(); ++i)
        names.push_back(m_runs[i]->backup);
    return names;
}

std::pair<const Controller::PlanRun *, std::string>
Controller::runOfId(const std::string &runId) const {
    const std::size_t slash = runId.find('/');
    if (slash == std::string::npos)
        return {m_runs.front().get(), runId};
    const std::string name = runId.substr(0, slash);
    for (std::size_t i = m_runs.size(); i-- > 1;) // the latest launch of that name
        if (m_runs[i]->backup == name)
            return {m_runs[i].get(), runId.substr(slash + 1)};
    return {nullptr, {}};
}

exec::NodeStatus Controller::status(const std::string &runId) const {
    auto [run, id] = runOfId(runId);
    return run ? run->interpreter->status(id) : exec::NodeStatus::Pending;
}

int Controller::iterations(const std::string &runId) const {
    auto [run, id] = runOfId(runId);
    return run ? run->interpreter->iterations(id) : 0;
}

Controller::PlanRun &Controller::ownerOf(const std::string &action) {
    auto it = m_running.find(action);
    return it != m_running.end() && it->second.run ? *it->second.run : *m_runs.front();
}

std::size_t Controller::runFor(const exec::Signal &signal) const {
    if (m_runs.size() == 1)
        return 0;
    if (signal.kind == exec::SignalKind::Ract) {
        auto it = m_running.find(signal.subject);
        if (it != m_running.end())
            for (std::size_t i = 0; i < m_runs.size(); ++i)
                if (m_runs[i].get() == it->second.run)
                    return i;
    }
    // Otherwise the first run, in launch order, that waits for it; the main plan when none
    // does, whose reaction then reports it ignored (semantics.md §3).
    const char *what = waitedAs(signal.kind);
    if (!what)
        return 0;
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        if (m_runs[i]->interpreter->completed())
            continue;
        for (const exec::Waiting &w : m_runs[i]->interpreter->waiting())
            if (w.what == what && w.name == signal.subject)
                return i;
    }
    return 0;
}

void Controller::launchBackup(const std::string &action, const std::string &by) {
    for (std::size_t i = 1; i < m_runs.size(); ++i)
        if (m_runs[i]->backup == action && !m_runs[i]->interpreter->completed()) {
            m_observers.alarm(m_time, action, "backup",
                              by + " asks for the backup plan " + action
                                  + ", which is already running");
            return;
        }
    if (m_running.count(action)) {
        m_observers.alarm(m_time, action, "backup",
                          by + " asks for the backup plan " + action
                              + ", which the main plan is running");
        return;
    }
    Result<std::shared_ptr<lang::Program>> program = backupProgram(*m_program, action);
    if (!program) {
        m_observers.alarm(m_time, action, "error", by + ": " + program.error());
        return;
    }
    // Runs that ended stay (the loops over m_runs hold indices), completed and idle.
    auto run = std::make_unique<PlanRun>();
    run->backup = action;
    run->program = std::move(program).value();
    run->interpreter = std::make_unique<exec::Interpreter>(run->program);
    connectObservers(*run);
    m_runs.push_back(std::move(run));
    m_observers.alarm(m_time, action, "backup", by + " launches the backup plan " + action);
}

} // namespace yalta::control
