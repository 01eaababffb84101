#include "monitor/replay_session.h"

#include "editor/large_stack_call.h"
#include "util/files.h"

#include <algorithm>

namespace yalta::monitor {

Result<std::unique_ptr<ReplaySession>> ReplaySession::load(std::shared_ptr<lang::Program> program,
                                                           const std::string &tracePath) {
    using Made = Result<std::unique_ptr<ReplaySession>>;
    Result<std::string> text = readFile(tracePath);
    if (!text)
        return Made::failure(text.error());
    Result<control::TraceReplay> replay =
        editor::onLargeStack([&] { return control::TraceReplay::load(program, text.value()); });
    if (!replay)
        return Made::failure(tracePath + ":" + replay.error());
    return Made::success(std::unique_ptr<ReplaySession>(
        new ReplaySession(std::move(program), std::move(replay).value())));
}

ReplaySession::ReplaySession(std::shared_ptr<lang::Program> program, control::TraceReplay replay)
    : m_program(std::move(program))
    , m_replay(std::move(replay)) {
    m_timer.setInterval(kPlayIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &ReplaySession::tick);
}

exec::NodeStatus ReplaySession::nodeStatus(const std::string &runId) const {
    auto it = m_statuses.find(runId);
    return it == m_statuses.end() ? exec::NodeStatus::Pending : it->second;
}

int ReplaySession::nodeIterations(const std::string &runId) const {
    auto it = m_iterations.find(runId);
    return it == m_iterations.end() ? 0 : it->second;
}

double ReplaySession::time() const {
    const control::ReplayReaction *reaction = current();
    return reaction ? reaction->time : 0.0;
}

const control::ReplayReaction *ReplaySession::current() const {
    return m_position == 0 ? nullptr : &m_replay.reactions()[m_position - 1];
}

void ReplaySession::forward() {
    const control::ReplayReaction &reaction = m_replay.reactions()[m_position];
    for (const control::StatusStep &s : reaction.statuses) {
        m_statuses[s.node] = s.after;
        emit nodeStatusChanged(QString::fromStdString(s.node), s.after);
    }
    for (const control::IterationStep &s : reaction.iterations) {
        m_iterations[s.node] = s.after;
        emit nodeIteration(QString::fromStdString(s.node), s.after);
    }
    ++m_position;
}

void ReplaySession::back() {
    --m_position;
    m_rewinding = true;
    const control::ReplayReaction &reaction = m_replay.reactions()[m_position];
    for (auto it = reaction.iterations.rbegin(); it != reaction.iterations.rend(); ++it) {
        m_iterations[it->node] = it->before;
        emit nodeIteration(QString::fromStdString(it->node), it->before);
    }
    for (auto it = reaction.statuses.rbegin(); it != reaction.statuses.rend(); ++it) {
        m_statuses[it->node] = it->before;
        emit nodeStatusChanged(QString::fromStdString(it->node), it->before);
    }
    m_rewinding = false;
}

void ReplaySession::seek(int position) {
    position = std::clamp(position, 0, count());
    if (position == m_position)
        return;
    while (m_position < position)
        forward();
    while (m_position > position)
        back();
    emit positionChanged(m_position);
    if (m_position == count())
        pause();
}

void ReplaySession::play() {
    if (m_position == count())
        seek(0); // playing a finished replay plays it again
    m_clock = time();
    m_wall.start();
    m_timer.start();
    emit stateChanged();
}

void ReplaySession::pause() {
    if (!m_timer.isActive())
        return;
    m_timer.stop();
    emit stateChanged();
}

void ReplaySession::tick() {
    m_clock += m_wall.restart() / 1000.0 * m_speed;
    if (m_position < count() && m_replay.reactions()[m_position].time <= m_clock)
        stepForward();
}

} // namespace yalta::monitor
