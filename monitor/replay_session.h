#pragma once

#include "control/trace_replay.h"
#include "monitor/status_feed.h"
#include "util/result.h"

#include <QElapsedTimer>
#include <QTimer>
#include <map>
#include <memory>
#include <string>

namespace yalta::monitor {

// The replay of a recorded run on the diagrams (gui.md §3): a TraceReplay and a position
// on its timeline, from 0 (before the first reaction) to count() (after the last). Moving
// forward announces each reaction's status changes as a live run does; moving back
// announces their previous statuses in reverse order, so the overlays and the composite
// windows follow either way. Playing moves on at most one reaction per kPlayIntervalMs and
// never ahead of the trace's clock scaled by speed(), so that every step can be seen.
class ReplaySession : public StatusFeed {
    Q_OBJECT

public:
    static constexpr int kPlayIntervalMs = 50;

    // Reads and checks the trace against the program (checked, shared with its document);
    // the error names the file and the line.
    static Result<std::unique_ptr<ReplaySession>> load(std::shared_ptr<lang::Program> program,
                                                       const std::string &tracePath);

    const lang::Program &program() const override { return *m_program; }
    exec::NodeStatus nodeStatus(const std::string &runId) const override;
    int nodeIterations(const std::string &runId) const override;

    const control::TraceReplay &replay() const { return m_replay; }
    int count() const { return static_cast<int>(m_replay.reactions().size()); }
    int position() const { return m_position; }
    // The trace's time at the position (0 before the first reaction).
    double time() const;
    // The reaction that led to the position, null at 0.
    const control::ReplayReaction *current() const;

    // Moves to a position (clamped to 0..count()), one reaction at a time.
    void seek(int position);
    void stepForward() { seek(m_position + 1); }
    void stepBack() { seek(m_position - 1); }
    void play();
    void pause();
    bool playing() const { return m_timer.isActive(); }
    // While a status announced is one a reaction had before it ran (seek going back).
    bool rewinding() const { return m_rewinding; }
    void setSpeed(double speed) { m_speed = speed; } // trace seconds per wall second
    double speed() const { return m_speed; }

signals:
    void positionChanged(int position);
    void stateChanged();

private:
    ReplaySession(std::shared_ptr<lang::Program> program, control::TraceReplay replay);
    void forward();
    void back();
    void tick();

    std::shared_ptr<lang::Program> m_program;
    control::TraceReplay m_replay;
    int m_position = 0;
    std::map<std::string, exec::NodeStatus> m_statuses;
    std::map<std::string, int> m_iterations;
    QTimer m_timer;
    QElapsedTimer m_wall;
    double m_speed = 1.0;
    bool m_rewinding = false;
    double m_clock = 0.0; // the trace time the wall clock has reached while playing
};

} // namespace yalta::monitor
