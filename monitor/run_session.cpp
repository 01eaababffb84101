#include "monitor/run_session.h"

#include "control/run_input_files.h"
#include "control/world_checkpoint.h"
#include "editor/large_stack_call.h"
#include "kb/value_text.h"
#include "lang/printer.h"
#include "robot/bridge_file.h"
#include "robot/robot_link.h"
#include "robot/robot_sensors.h"
#include "script/environment_script.h"
#include "util/files.h"
#include "world/primitive_call.h"

#include <limits>

namespace yalta::monitor {

namespace {

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

const char *typeOf(const expr::Value &value) {
    switch (value.index()) {
    case 1:
        return "a truth value";
    case 2:
        return "a number";
    case 3:
        return "a string";
    case 4:
        return "a vector";
    default:
        return "null";
    }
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
    m_controller = std::move(resumed).value();
    m_statusSubscription = m_controller->observeInterpreters(*this);
    m_traceSubscription = m_controller->observe(m_traceWriter);
    m_resumed = mode.value();
    m_target = m_controller->time();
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
    control::ControllerObserver &observer = session;
    session.m_controller =
        std::make_unique<control::Controller>(session.m_program, session.m_file.kb, *session.m_link,
                                              nullptr, observer, control::Controller::Options{});
    exec::InterpreterObserver &statuses = session;
    session.m_statusSubscription = session.m_controller->observeInterpreters(statuses);
    session.m_traceSubscription = session.m_controller->observe(session.m_traceWriter);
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
    m_controller = std::make_unique<control::Controller>(
        m_program, m_file.kb, *m_world, m_script.get(), observer, control::Controller::Options{});
    m_statusSubscription = m_controller->observeInterpreters(*this);
    m_traceSubscription = m_controller->observe(m_traceWriter);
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
    m_target = clock(); // no banked time from the old speed
    m_wall.start();
}

bool RunSession::runToEnd(long long maxAdvances) {
    for (long long i = 0; i < maxAdvances && advanceOnce(); ++i) {
    }
    emit stateChanged();
    return completed();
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
        if (w.what == "action" && w.state == "exec" && manual(w.name))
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
        state = playing() ? tr("running") : tr("paused");
    const std::vector<std::string> trapped = trappedActions();
    if (!trapped.empty()) {
        QStringList names;
        for (const std::string &name : trapped)
            names << qs(name);
        state += tr(", trapped: %1").arg(names.join(QStringLiteral(", ")));
    }
    return state;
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
        if (m_link && m_link->pending() && !m_pauseRequested) {
            m_controller->advance(); // what the robot said, at the robot's time
            continue;
        }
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
    // Waiting for something scheduled after `time`: the clock stands at `time`, as the
    // display's would.
    m_controller->advanceClockTo(time);
    m_target = m_controller->time();
    emit stateChanged();
}

void RunSession::slot() {
    const double wall = m_wall.restart() / 1000.0;
    // On a robot the clock is the robot's: no speed, no jump ahead.
    m_target = m_link                ? m_link->clock().value_or(0.0)
               : m_speed == kFastest ? std::numeric_limits<double>::infinity()
                                     : m_target + wall * m_speed;
    const long long stepBefore = m_controller->step();
    const double timeBefore = m_controller->time();
    const double clockBefore = clock();
    const bool canMove = advanceUntil(m_target, kMaxAdvancesPerSlot, kSlotBudgetMs);
    // Waiting for the operator, or as fast as possible: wall time spent now must not be
    // banked for later.
    if (!canMove || m_speed == kFastest)
        m_target = m_controller->time();
    // Waiting for something scheduled: the clock runs on towards it at the chosen speed.
    const std::optional<double> next = m_controller->nextTime();
    m_clock = canMove && next ? std::min(m_target, *next) : m_controller->time();
    const double reachedByAdvances = m_controller->time();
    // The controller's clock goes along with the one shown, so that an operator's input
    // given now reacts at the time the operator sees (issue 18); at *fastest* the wait was
    // jumped over already.
    if (canMove && m_speed != kFastest)
        m_controller->advanceClockTo(m_clock);
    if (completed() || m_controller->error())
        m_timer.stop();
    // Once per turn, not per reaction: what waits is known only after the controller has
    // answered the reaction's outputs (a motion started, a confirmation asked).
    // The wait's clock alone moving is a clockMoved(), not a change of state.
    if (!playing() || m_controller->step() != stepBefore || reachedByAdvances != timeBefore)
        emit stateChanged();
    else if (clock() != clockBefore)
        emit clockMoved(clock());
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
    if (m_link)
        return Status::failure("on a robot, teleoperate with the robot's own controls");
    m_file.kb.setTime(m_controller->time());
    Status moved = m_world->jog(effector, Eigen::Vector3d(dx, dy, dz));
    if (!moved)
        return moved;
    return edited("jog " + effector + " by " + expr::valueText(expr::Vec3{dx, dy, dz}));
}

Status RunSession::grasp(const std::string &effector, const std::string &object) {
    if (m_link)
        return Status::failure("on a robot, teleoperate with the robot's own controls");
    m_file.kb.setTime(m_controller->time());
    // An instantaneous primitive of its own: it ends (or fails) within start().
    world::PrimitiveCall call{"operator." + effector, "grasp", {}, 0.0};
    call.args["effector"] = effector;
    call.args["object"] = object;
    for (const world::WorldEvent &e : m_world->start(call))
        if (e.kind == world::WorldEventKind::Failed)
            return Status::failure(e.reason);
    return edited("grasp " + object + " with " + effector);
}

Status RunSession::release(const std::string &effector) {
    if (m_link)
        return Status::failure("on a robot, teleoperate with the robot's own controls");
    m_file.kb.setTime(m_controller->time());
    world::PrimitiveCall call{"operator." + effector, "release", {}, 0.0};
    call.args["effector"] = effector;
    for (const world::WorldEvent &e : m_world->start(call))
        if (e.kind == world::WorldEventKind::Failed)
            return Status::failure(e.reason);
    return edited("release with " + effector);
}

Status RunSession::edited(const std::string &what) {
    m_controller->operatorEdited(what);
    emit stateChanged(); // a rule may have asked for something: the run can move again
    return succeeded();
}

Status RunSession::defineClass(const std::string &name, const std::string &parent) {
    m_file.kb.setTime(m_controller->time());
    Status made = m_file.kb.defineClass(name, parent, {});
    if (!made)
        return made;
    return edited("class " + name + (parent.empty() ? std::string() : " : " + parent));
}

Status RunSession::createInstance(const std::string &name,
                                  const std::string &className,
                                  const std::string &container) {
    kb::KnowledgeBase &kb = m_file.kb;
    kb.setTime(m_controller->time());
    if (!container.empty() && !kb.findObject(container))
        return Status::failure("unknown container '" + container + "'");
    Status made = kb.createObject(name, className, {});
    if (!made)
        return made;
    if (!container.empty()) {
        Status placed = kb.setContainer(name, container);
        if (!placed) {
            kb.destroyObject(name); // refused whole
            return placed;
        }
    }
    return edited("instance " + name + " : " + className
                  + (container.empty() ? std::string() : " in " + container));
}

Status RunSession::setValueText(const std::string &path, const std::string &text) {
    kb::KnowledgeBase &kb = m_file.kb;
    kb.setTime(m_controller->time());
    if (kb.isSensor(path))
        return Status::failure("*" + path + " is a sensor: the world computes it");
    Result<expr::Value> value = kb::parseValueText(text, kb);
    if (!value)
        return Status::failure(value.error());
    // Typed: the world and the rules read a path as the type it has (a position a vector).
    std::optional<expr::Value> before = kb.read(path);
    if (before && !std::holds_alternative<std::monostate>(*before)
        && before->index() != value.value().index())
        return Status::failure("*" + path + " holds " + typeOf(*before) + ", not "
                               + typeOf(value.value()));
    Status set = kb.setValue(path, value.value());
    if (!set)
        return set;
    return edited("set " + path + " = " + expr::valueText(value.value()));
}

Result<kb::Fact> RunSession::declaredFact(const std::string &text) const {
    Result<kb::Fact> fact = kb::parseFactText(text, m_file.kb);
    if (!fact)
        return fact;
    const kb::Fact &f = fact.value();
    for (const lang::RelationDecl &r : m_program->relations) {
        if (r.name.text != f.relation)
            continue;
        if (r.arity != static_cast<int>(f.args.size()))
            return Result<kb::Fact>::failure("relation " + f.relation + " takes "
                                             + std::to_string(r.arity) + " arguments, not "
                                             + std::to_string(f.args.size()));
        return fact;
    }
    return Result<kb::Fact>::failure("the plan declares no relation '" + f.relation + "'");
}

Status RunSession::addFactText(const std::string &text) {
    m_file.kb.setTime(m_controller->time());
    Result<kb::Fact> fact = declaredFact(text);
    if (!fact)
        return Status::failure(fact.error());
    if (m_file.kb.hasFact(fact.value()))
        return Status::failure(kb::factText(fact.value()) + " already holds");
    Status added = m_file.kb.addFact(fact.value());
    if (!added)
        return added;
    return edited("add " + kb::factText(fact.value()));
}

Status RunSession::removeFactText(const std::string &text) {
    m_file.kb.setTime(m_controller->time());
    Result<kb::Fact> fact = declaredFact(text);
    if (!fact)
        return Status::failure(fact.error());
    if (!m_file.kb.hasFact(fact.value()))
        return Status::failure(kb::factText(fact.value()) + " does not hold");
    Status removed = m_file.kb.delFact(fact.value());
    if (!removed)
        return removed;
    return edited("del " + kb::factText(fact.value()));
}

Result<std::vector<std::string>>
RunSession::addStock(const std::string &stock, const std::string &className, int count) {
    using Made = Result<std::vector<std::string>>;
    kb::KnowledgeBase &kb = m_file.kb;
    kb.setTime(m_controller->time());
    if (!kb.findObject(stock))
        return Made::failure("unknown stock '" + stock + "'");
    if (!kb.findClass(className))
        return Made::failure("unknown class '" + className + "'");
    if (count < 1)
        return Made::failure("add at least one item to the stock");
    std::optional<expr::Value> at = kb.read(stock + ".position");
    kb::Attributes values;
    if (at && std::holds_alternative<expr::Vec3>(*at))
        values["position"] = *at;
    std::vector<std::string> names;
    for (int k = 1; static_cast<int>(names.size()) < count; ++k) {
        const std::string name = className + "_" + std::to_string(k);
        if (kb.findObject(name))
            continue;
        Status made = kb.createObject(name, className, values);
        if (made)
            made = kb.setContainer(name, stock);
        if (!made) {
            for (const std::string &n : names)
                kb.destroyObject(n);
            return Made::failure(made.error());
        }
        names.push_back(name);
    }
    std::string what = "stock " + stock + " +" + std::to_string(count) + " " + className + ":";
    for (const std::string &n : names)
        what += " " + n;
    edited(what);
    return Made::success(std::move(names));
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
