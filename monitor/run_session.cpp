#include "monitor/run_session.h"

#include "control/embedded_run.h"
#include "control/environment_script.h"
#include "util/files.h"

#include <limits>

namespace yalta::monitor {

namespace {

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

} // namespace

Result<std::unique_ptr<RunSession>> RunSession::create(std::shared_ptr<lang::Program> program,
                                                       const std::string &worldFile,
                                                       const std::string &scriptFile) {
    using Made = Result<std::unique_ptr<RunSession>>;
    Result<std::string> worldText = worldFile.empty()
                                        ? Result<std::string>::success(control::defaultWorldText())
                                        : readFile(worldFile);
    if (!worldText)
        return Made::failure(worldText.error());
    Result<kb::WorldFile> world = kb::readWorldFile(worldText.value());
    if (!world)
        return Made::failure((worldFile.empty() ? std::string("the embedded world") : worldFile)
                             + ": " + world.error());
    std::unique_ptr<control::ScriptedEnvironment> script;
    if (!scriptFile.empty()) {
        Result<std::string> scriptText = readFile(scriptFile);
        if (!scriptText)
            return Made::failure(scriptText.error());
        Result<control::EnvironmentScript> parsed =
            control::parseEnvironmentScript(scriptText.value());
        if (!parsed)
            return Made::failure(scriptFile + ":" + parsed.error());
        script = std::make_unique<control::ScriptedEnvironment>(parsed.value());
    }
    return Made::success(std::unique_ptr<RunSession>(
        new RunSession(std::move(program), std::move(world).value(), std::move(script))));
}

RunSession::RunSession(std::shared_ptr<lang::Program> program,
                       kb::WorldFile file,
                       std::unique_ptr<control::ScriptedEnvironment> script)
    : m_program(std::move(program))
    , m_file(std::move(file))
    , m_world(std::make_unique<world::World>(m_file.kb, m_file.faults))
    , m_script(std::move(script)) {
    // The observer bases are private: converted here, where they are accessible.
    control::ControllerObserver &observer = *this;
    m_controller = std::make_unique<control::Controller>(
        m_program, m_file.kb, *m_world, m_script.get(), observer, control::Controller::Options{});
    m_controller->setInterpreterObserver(this);
    m_timer.setInterval(kSlotIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &RunSession::slot);
}

RunSession::~RunSession() = default;

void RunSession::play() {
    if (completed() || m_controller->error())
        return;
    m_pauseRequested = false;
    m_target = std::max(m_target, m_controller->time());
    m_wall.start();
    m_timer.start();
    emit stateChanged();
}

void RunSession::pause() {
    m_timer.stop();
    m_pauseRequested = true;
    emit stateChanged();
}

void RunSession::step() {
    m_timer.stop();
    // The robot's ticks between two reactions are not reactions: go on to the next one.
    for (int i = 0; i < 100'000; ++i) {
        control::Controller::Advance done = m_controller->advance();
        if (done != control::Controller::Advance::Waited)
            break;
    }
    m_target = m_controller->time();
    emit stateChanged();
}

void RunSession::setSpeed(double speed) {
    m_speed = speed;
    m_target = m_controller->time(); // no banked time from the old speed
    m_wall.start();
}

bool RunSession::runToEnd(long long maxAdvances) {
    for (long long i = 0; i < maxAdvances && advanceOnce(); ++i) {
    }
    emit stateChanged();
    return completed();
}

bool RunSession::completed() const {
    return m_controller->interpreter().completed();
}

bool RunSession::stalled() const {
    return !completed() && !m_controller->error() && !m_controller->nextTime();
}

QString RunSession::stateText() const {
    if (completed())
        return tr("completed");
    if (m_controller->error())
        return tr("error: %1").arg(qs(*m_controller->error()));
    if (m_controller->interrupted())
        return tr("interrupted");
    if (stalled())
        return tr("waiting for the operator");
    return playing() ? tr("running") : tr("paused");
}

bool RunSession::advanceOnce() {
    if (!m_controller->nextTime())
        return false;
    m_controller->advance();
    return !m_controller->error();
}

bool RunSession::advanceUntil(double target, int limit, int budgetMs) {
    QElapsedTimer budget;
    budget.start();
    for (int i = 0; i < limit && (budgetMs <= 0 || budget.elapsed() < budgetMs); ++i) {
        std::optional<double> next = m_controller->nextTime();
        if (!next || m_controller->error())
            return false;
        if (*next > target || m_pauseRequested)
            return true;
        m_controller->advance();
    }
    return true;
}

void RunSession::runUntil(double time) {
    m_pauseRequested = false;
    advanceUntil(time, std::numeric_limits<int>::max(), 0);
    m_target = m_controller->time();
    emit stateChanged();
}

void RunSession::slot() {
    const double wall = m_wall.restart() / 1000.0;
    m_target =
        m_speed == kFastest ? std::numeric_limits<double>::infinity() : m_target + wall * m_speed;
    const long long stepBefore = m_controller->step();
    const double timeBefore = m_controller->time();
    const bool canMove = advanceUntil(m_target, kMaxAdvancesPerSlot, kSlotBudgetMs);
    // Waiting for the operator, or as fast as possible: wall time spent now must not be
    // banked for later.
    if (!canMove || m_speed == kFastest)
        m_target = m_controller->time();
    if (completed() || m_controller->error())
        m_timer.stop();
    // Once per turn, not per reaction: what waits is known only after the controller has
    // answered the reaction's outputs (a motion started, a confirmation asked).
    if (!playing() || m_controller->step() != stepBefore || m_controller->time() != timeBefore)
        emit stateChanged();
}

void RunSession::queue(exec::Signal signal) {
    m_controller->queueOperatorInput(std::move(signal));
    emit stateChanged(); // the run can move again
}

void RunSession::chooseBranch(const std::string &alternative, long long branch) {
    exec::Signal s;
    s.kind = exec::SignalKind::Ralt;
    s.subject = alternative;
    s.branch = branch;
    queue(std::move(s));
}

void RunSession::sendEvent(const std::string &event) {
    exec::Signal s;
    s.kind = exec::SignalKind::Revent;
    s.subject = event;
    queue(std::move(s));
}

void RunSession::actOn(const std::string &action, const std::string &word) {
    if (word == "end" || word == "terminate")
        m_manual.erase(action);
    queue(exec::Signal::ract(
        action, word, word == "stop" ? std::optional<std::string>("operator") : std::nullopt));
}

void RunSession::confirm(const std::string &action) {
    exec::Signal s;
    s.kind = exec::SignalKind::Rconfirm;
    s.subject = action;
    queue(std::move(s));
}

void RunSession::interruptAll() {
    m_controller->interruptAll();
    emit stateChanged();
}

void RunSession::resumeAll() {
    m_controller->resumeAll();
    emit stateChanged();
}

Status RunSession::jog(const std::string &effector, double dx, double dy, double dz) {
    Status moved = m_world->jog(effector, Eigen::Vector3d(dx, dy, dz));
    emit stateChanged();
    return moved;
}

std::string RunSession::nodeOfAction(const std::string &action) const {
    for (const exec::Waiting &w : m_controller->interpreter().waiting())
        if (w.what == "action" && w.name == action)
            return w.node;
    return {};
}

void RunSession::reaction(long long step,
                          double time,
                          const std::vector<exec::Signal> &inputs,
                          const exec::Reaction &reaction) {
    for (const exec::Signal &s : inputs)
        emit signalTraced(step, time, tr("in"), qs(exec::toText(s)));
    for (const exec::Signal &s : reaction.outputs)
        emit signalTraced(step, time, tr("out"), qs(exec::toText(s)));
    for (const exec::IgnoredInput &ignored : reaction.ignored)
        emit signalTraced(step, time, tr("ignored"),
                          qs(exec::toText(ignored.signal) + ": " + ignored.reason));
    emit reacted(step, time);
}

void RunSession::kbChanged(const kb::Change &change) {
    std::string text = std::string(kb::changeKindName(change.kind)) + " " + change.subject;
    if (change.kind == kb::ChangeKind::SetValue)
        text += " = " + exec::valueText(change.after);
    emit kbEdited(change.time, qs(text));
}

void RunSession::ruleFired(const kb::RuleFiring &firing) {
    emit ruleTriggered(firing.time, qs(firing.action), qs(firing.rule));
}

void RunSession::robot(double time,
                       const std::string &action,
                       const std::string &what,
                       const std::string &reason) {
    // Back resumes a motion halted on the robot (gui.md §3: only an interrupted action).
    if (what == "stop")
        m_halted.insert(action);
    else if (what == "start" || what == "back" || what == "end" || what == "cancel")
        m_halted.erase(action);
    if (what == "manual")
        m_manual.insert(action);
    emit robotReported(time, qs(action), qs(what), qs(reason));
}

void RunSession::alarm(double time,
                       const std::string &action,
                       const std::string &cause,
                       const std::string &reason) {
    emit alarmRaised(time, qs(action), qs(cause), qs(reason), qs(nodeOfAction(action)));
}

void RunSession::operatorInput(double time, const exec::Signal &input) {
    emit signalTraced(m_controller->step() + 1, time, tr("operator"), qs(exec::toText(input)));
}

void RunSession::statusChanged(const std::string &nodeId, exec::NodeStatus status) {
    emit nodeStatusChanged(qs(nodeId), status);
}

void RunSession::loopIteration(const std::string &nodeId, int iteration) {
    emit nodeIteration(qs(nodeId), iteration);
}

} // namespace yalta::monitor
