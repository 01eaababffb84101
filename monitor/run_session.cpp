#include "monitor/run_session.h"

#include "control/run_input_files.h"
#include "control/world_checkpoint.h"
#include "editor/large_stack_call.h"
#include "lang/printer.h"
#include "robot/alarm_publisher.h"
#include "robot/bridge_file.h"
#include "robot/robot_link.h"
#include "robot/robot_sensors.h"
#include "script/environment_script.h"
#include "util/files.h"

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
    // Deeply nested JSON or script text is refused as the CLI refuses it (editor's
    // large_stack_call.h).
    Result<kb::WorldFile> world =
        editor::onLargeStack([&] { return control::readWorldFileOrEmbedded(worldFile); });
    if (!world)
        return Made::failure(world.error());
    std::unique_ptr<script::ScriptedEnvironment> script;
    if (!scriptFile.empty()) {
        Result<script::EnvironmentScript> parsed =
            editor::onLargeStack([&] { return control::readScriptFile(scriptFile); });
        if (!parsed)
            return Made::failure(parsed.error());
        script = std::make_unique<script::ScriptedEnvironment>(parsed.value());
    }
    std::unique_ptr<RunSession> session(
        new RunSession(std::move(program), std::move(world).value(), std::move(script)));
    if (session->program().isCheckpoint()) {
        Status resumed = session->resume();
        if (!resumed)
            return Made::failure(resumed.error());
    }
    return Made::success(std::move(session));
}

Status RunSession::resume() {
    control::ControllerObserver &observer = *this;
    Result<exec::ResumeMode> mode =
        control::prepareResume(*m_program, m_file, *m_world, m_script.get());
    if (!mode)
        return Status::failure(mode.error());
    Result<std::unique_ptr<control::Controller>> resumed =
        control::Controller::resume(m_program, m_file.kb, *m_world, m_script.get(), observer,
                                    control::Controller::Options{}, mode.value());
    if (!resumed)
        return Status::failure(resumed.error());
    attach(std::move(resumed).value());
    m_resumed = mode.value();
    return succeeded();
}

exec::EditVerdict RunSession::applyEdit(const exec::PlanEdit &edit) {
    exec::EditVerdict verdict = m_controller->applyEdit(edit);
    emit stateChanged();
    return verdict;
}

Status RunSession::saveCheckpoint(const std::string &path) const {
    std::vector<lang::SExpr> extra;
    if (m_script)
        extra.push_back(m_script->progress());
    Result<lang::Program> checkpoint = m_controller->checkpoint(std::move(extra));
    if (!checkpoint)
        return Status::failure(checkpoint.error());
    Status written = writeFileAtomically(path, lang::print(checkpoint.value()));
    if (!written)
        return written;
    return writeFileAtomically(control::checkpointWorldFile(path),
                               control::checkpointWorldText(m_file.kb, m_file.faults, *m_world));
}

Status RunSession::saveTrace(const std::string &path) {
    m_traceWriter.flush();
    std::string text = m_traceText.str();
    if (m_controller->completed()) {
        std::ostringstream endLine;
        control::TraceWriter(endLine).end("completed", m_controller->step(),
                                          m_controller->lastReactionTime(), {}, 0);
        text += endLine.str();
    }
    return writeFileAtomically(path, text);
}

exec::NodeStatus RunSession::nodeStatus(const std::string &shownId) const {
    return m_controller->status(m_ids.original(shownId));
}

int RunSession::nodeIterations(const std::string &shownId) const {
    return m_controller->iterations(m_ids.original(shownId));
}

Result<std::unique_ptr<RunSession>>
RunSession::createOnRobot(std::shared_ptr<lang::Program> program,
                          const std::string &worldFile,
                          const std::string &url,
                          const std::string &bridgeFile) {
    using Made = Result<std::unique_ptr<RunSession>>;
    if (program->isCheckpoint())
        return Made::failure("a checkpoint cannot run on a robot");
    Result<robot::BridgeFile> bridge = robot::readBridgeFile(bridgeFile);
    if (!bridge)
        return Made::failure(bridge.error());
    Made made = create(std::move(program), worldFile, "");
    if (!made)
        return made;
    RunSession &session = *made.value();
    // The robot, not the simulated world, runs the primitives from now on: the controller
    // is made again over the link, before any reaction.
    session.m_sensors = std::make_unique<robot::RobotSensors>(session.m_file.kb);
    session.m_link = std::make_unique<robot::RobotLink>(
        std::move(bridge).value(), session.m_file.kb, QUrl(QString::fromStdString(url)));
    session.m_alarmPublisher = std::make_unique<robot::AlarmPublisher>(*session.m_link);
    control::ControllerObserver &observer = session;
    session.attach(std::make_unique<control::Controller>(session.m_program, session.m_file.kb,
                                                         *session.m_link, nullptr, observer,
                                                         control::Controller::Options{}));
    session.m_link->open();
    session.m_link->startClock();
    return made;
}

RunSession::RunSession(std::shared_ptr<lang::Program> program,
                       kb::WorldFile file,
                       std::unique_ptr<script::ScriptedEnvironment> script)
    : m_program(std::move(program))
    , m_file(std::move(file))
    , m_world(std::make_unique<world::World>(m_file.kb, m_file.faults))
    , m_script(std::move(script))
    , m_ids(*m_program) {
    // The observer bases are private: converted here, where they are accessible.
    control::ControllerObserver &observer = *this;
    attach(std::make_unique<control::Controller>(m_program, m_file.kb, *m_world, m_script.get(),
                                                 observer, control::Controller::Options{}));
}

RunSession::~RunSession() = default;

void RunSession::attach(std::unique_ptr<control::Controller> controller) {
    // The old parts act on the old controller: they go first.
    m_kbEdits.reset();
    m_teleoperation.reset();
    m_operatorCommands.reset();
    m_clock.reset();
    m_controller = std::move(controller);
    m_statusSubscription = m_controller->observeInterpreters(*this);
    m_traceSubscription = m_controller->observe(m_traceWriter);
    if (m_alarmPublisher)
        m_alarmSubscription = m_controller->observe(*m_alarmPublisher);
    m_clock = std::make_unique<RunClock>(*m_controller, m_link.get());
    m_operatorCommands = std::make_unique<OperatorCommands>(*m_controller);
    m_teleoperation =
        std::make_unique<Teleoperation>(*m_controller, m_file.kb, *m_world, m_link != nullptr);
    m_kbEdits = std::make_unique<KbEdits>(*m_controller, m_file.kb, *m_program);
    connect(m_clock.get(), &RunClock::stateChanged, this, &RunSession::stateChanged);
    connect(m_operatorCommands.get(), &OperatorCommands::stateChanged, this,
            &RunSession::stateChanged);
    connect(m_teleoperation.get(), &Teleoperation::stateChanged, this, &RunSession::stateChanged);
    connect(m_kbEdits.get(), &KbEdits::stateChanged, this, &RunSession::stateChanged);
}

bool RunSession::completed() const {
    return m_controller->completed();
}

bool RunSession::stalled() const {
    return !completed() && !m_controller->error() && !m_controller->nextTime();
}

bool RunSession::waitsForOperator() const {
    if (!m_controller->awaitingConfirmation().empty())
        return true;
    for (const exec::Waiting &w : m_controller->waiting()) {
        if (w.what == "alt" || w.what == "event" || (w.what == "action" && w.state == "trap"))
            return true;
        if (w.what == "action" && w.state == "exec" && m_operatorCommands->manual(w.name))
            return true;
    }
    return false;
}

std::vector<std::string> RunSession::trappedActions() const {
    std::vector<std::string> trapped;
    for (const exec::Waiting &w : m_controller->waiting())
        if (w.what == "action" && w.state == "trap")
            trapped.push_back(w.name);
    return trapped;
}

QString RunSession::stateText() const {
    if (completed())
        return tr("completed");
    if (m_controller->error())
        return tr("error: %1").arg(qs(*m_controller->error()));
    if (m_controller->interrupted())
        return tr("interrupted");
    QString state;
    if (stalled())
        state = waitsForOperator() ? tr("waiting for the operator")
                                   : tr("stalled: nothing more can happen");
    else
        state = m_clock->playing() ? tr("running") : tr("paused");
    const std::vector<std::string> trapped = trappedActions();
    if (!trapped.empty()) {
        QStringList names;
        for (const std::string &name : trapped)
            names << qs(name);
        state += tr(", trapped: %1").arg(names.join(QStringLiteral(", ")));
    }
    return state;
}

std::string RunSession::nodeOfAction(const std::string &action) const {
    for (const exec::Waiting &w : m_controller->waiting())
        if (w.what == "action" && w.name == action)
            return m_ids.shown(w.node);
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
        text += " = " + expr::valueText(change.after);
    emit kbEdited(change.time, qs(text));
}

void RunSession::ruleFired(const kb::RuleFiring &firing) {
    emit ruleTriggered(firing.time, qs(firing.action), qs(firing.rule));
}

void RunSession::robot(double time,
                       const std::string &action,
                       const std::string &what,
                       const std::string &reason) {
    m_operatorCommands->robotReported(action, what);
    emit robotReported(time, qs(action), qs(what), qs(reason));
}

void RunSession::alarm(double time,
                       const std::string &action,
                       const std::string &cause,
                       const std::string &reason) {
    std::string node = nodeOfAction(action);
    // A condition the KB could not evaluate ("condition NAME: why") belongs to the cond or
    // tq node that asked for it.
    const std::string prefix = "condition ";
    if (node.empty() && action.empty() && reason.compare(0, prefix.size(), prefix) == 0) {
        const std::string name = reason.substr(prefix.size(), reason.find(':') - prefix.size());
        for (const exec::Waiting &w : m_controller->waiting())
            if (w.what == "condition" && w.name == name) {
                node = m_ids.shown(w.node);
                break;
            }
    }
    emit alarmRaised(time, qs(action), qs(cause), qs(reason), qs(node));
}

void RunSession::operatorInput(double time, const exec::Signal &input) {
    emit signalTraced(m_controller->step() + 1, time, tr("operator"), qs(exec::toText(input)));
}

void RunSession::operatorEdit(double time, const std::string &what) {
    emit signalTraced(m_controller->step(), time, tr("operator"), qs(what));
}

void RunSession::statusChanged(const std::string &nodeId, exec::NodeStatus status) {
    for (const std::string &shown : m_ids.shownAll(nodeId))
        emit nodeStatusChanged(qs(shown), status);
}

void RunSession::loopIteration(const std::string &nodeId, int iteration) {
    emit nodeIteration(qs(m_ids.shown(nodeId)), iteration);
}

} // namespace yalta::monitor
