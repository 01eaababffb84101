#include "monitor/operator_commands.h"

#include "control/controller.h"

#include <optional>
#include <utility>

namespace yalta::monitor {

OperatorCommands::OperatorCommands(control::Controller &controller, QObject *parent)
    : QObject(parent)
    , m_controller(controller) {}

void OperatorCommands::queue(exec::Signal signal) {
    m_controller.queueOperatorInput(std::move(signal));
    emit stateChanged(); // the run can move again
}

void OperatorCommands::chooseBranch(const std::string &alternative, long long branch) {
    exec::Signal s;
    s.kind = exec::SignalKind::Ralt;
    s.subject = alternative;
    s.branch = branch;
    queue(std::move(s));
}

void OperatorCommands::sendEvent(const std::string &event) {
    exec::Signal s;
    s.kind = exec::SignalKind::Revent;
    s.subject = event;
    queue(std::move(s));
}

void OperatorCommands::actOn(const std::string &action, const std::string &word) {
    if (word == "end" || word == "terminate")
        m_manual.erase(action);
    queue(exec::Signal::ract(
        action, word, word == "stop" ? std::optional<std::string>("operator") : std::nullopt));
}

void OperatorCommands::confirm(const std::string &action) {
    exec::Signal s;
    s.kind = exec::SignalKind::Rconfirm;
    s.subject = action;
    queue(std::move(s));
}

void OperatorCommands::interruptAll() {
    m_controller.interruptAll();
    emit stateChanged();
}

void OperatorCommands::resumeAll() {
    m_controller.resumeAll();
    emit stateChanged();
}

void OperatorCommands::robotReported(const std::string &action, const std::string &what) {
    // Back resumes a motion halted on the robot (gui.md §3: only an interrupted action).
    if (what == "stop")
        m_halted.insert(action);
    else if (what == "start" || what == "back" || what == "end" || what == "cancel")
        m_halted.erase(action);
    if (what == "manual")
        m_manual.insert(action);
}

} // namespace yalta::monitor
