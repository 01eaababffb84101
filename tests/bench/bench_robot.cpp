// The robot link's round trips on loopback (issue 16): from Qact(a, start) to the goal on
// the wire (the test rosbridge server has read it), and from the result on the wire to
// Ract(a, end) delivered to the plan. Each iteration runs a fresh one-action plan over the
// same link. Its own main: the link and the server run on a QCoreApplication's loop.
//   build/tests/bench/yalta_bench_robot
#include "control/controller.h"
#include "control/embedded_run.h"
#include "kb/world_file.h"
#include "lang/analysis.h"
#include "robot/bridge_file.h"
#include "robot/robot_link.h"
#include "rosbridge_test_server.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>

namespace {

using namespace yalta;
using Clock = std::chrono::steady_clock;

const char *const kPlan = R"((yalta 1)
(class aller
  (kind atomic)
  (params effecteur ou)
  (primitive move (effector effecteur) (target ou)))
(action a aller (effecteur "bras1") (ou (vec 0.4 0 0.3)))
(plan p (act ActAtom a))
)";

// Times the reaction that starts the action and the one that gets its end.
class Stamps : public control::ControllerObserver {
public:
    void reaction(long long,
                  double,
                  const std::vector<exec::Signal> &inputs,
                  const exec::Reaction &reaction) override {
        for (const exec::Signal &s : reaction.outputs)
            if (s.kind == exec::SignalKind::Qact && s.word == "start")
                started = Clock::now();
        for (const exec::Signal &s : inputs)
            if (s.kind == exec::SignalKind::Ract && s.word == "end")
                ended = Clock::now();
    }
    std::optional<Clock::time_point> started, ended;
};

void spinUntil(const std::function<bool()> &done) {
    QDeadlineTimer deadline(5000);
    while (!done() && !deadline.hasExpired())
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
}

struct Rig {
    robot::test::RosbridgeTestServer server;
    kb::WorldFile world = std::move(kb::readWorldFile(control::defaultWorldText())).value();
    std::shared_ptr<lang::Program> program =
        std::make_shared<lang::Program>(lang::analyze(kPlan).program);
    std::unique_ptr<robot::RobotLink> link;
    Clock::time_point onTheWire;

    Rig() {
        robot::BridgeFile bridge = std::move(robot::parseBridge(R"({"bridge": 1,
            "primitives": {"move": {"action": "/{effector}/move_to", "type": "t/action/M",
                                    "goal": {"target": {"param": "target"}}}}})"))
                                       .value();
        server.setDefault({robot::test::RosbridgeTestServer::Play::Hang, 0, ""});
        QObject::connect(&server, &robot::test::RosbridgeTestServer::operation,
                         [this](const QString &op) {
                             if (op == "send_action_goal")
                                 onTheWire = Clock::now();
                         });
        link = std::make_unique<robot::RobotLink>(bridge, world.kb,
                                                  QUrl(QString::fromStdString(server.url())));
        link->open();
        spinUntil([&] { return link->isConnected(); });
        link->startClock();
    }

    // One plan: returns {start -> goal on the wire, result on the wire -> Ract(a, end)}.
    std::pair<double, double> once() {
        Stamps stamps;
        control::Controller controller(program, world.kb, *link, nullptr, stamps, {});
        std::size_t goals = server.received("send_action_goal").size();
        while (!stamps.started)
            controller.advance();
        spinUntil([&] { return server.received("send_action_goal").size() > goals; });
        double toWire = std::chrono::duration<double>(onTheWire - *stamps.started).count();
        std::string id = server.received("send_action_goal").back()["id"];
        spinUntil([&] { return link->pending(); }); // the first feedback
        link->poll();
        Clock::time_point resultSent = Clock::now();
        server.succeed(id);
        while (!stamps.ended) {
            spinUntil([&] { return link->pending(); });
            while (link->pending() || controller.nextTime() <= link->clock())
                if (controller.advance() == control::Controller::Advance::Idle || stamps.ended)
                    break;
        }
        double toEnd = std::chrono::duration<double>(*stamps.ended - resultSent).count();
        return {toWire, toEnd};
    }
};

Rig *rig = nullptr;

void report(benchmark::State &state, std::vector<double> &samples) {
    std::sort(samples.begin(), samples.end());
    state.counters["median_us"] = samples[samples.size() / 2] * 1e6;
    state.counters["p90_us"] = samples[samples.size() * 9 / 10] * 1e6;
}

// Times one round trip per iteration, `leg` choosing which of its two legs counts.
template<typename Leg>
void timeLeg(benchmark::State &state, Leg leg) {
    std::vector<double> samples;
    for (auto _ : state) {
        double t = leg(rig->once());
        samples.push_back(t);
        state.SetIterationTime(t);
    }
    report(state, samples);
}

void BM_StartToGoalOnTheWire(benchmark::State &state) {
    timeLeg(state, [](const auto &legs) { return legs.first; });
}
BENCHMARK(BM_StartToGoalOnTheWire)->Iterations(500)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_ResultToRactEnd(benchmark::State &state) {
    timeLeg(state, [](const auto &legs) { return legs.second; });
}
BENCHMARK(BM_ResultToRactEnd)->Iterations(500)->UseManualTime()->Unit(benchmark::kMicrosecond);

} // namespace

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    Rig r;
    rig = &r;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
