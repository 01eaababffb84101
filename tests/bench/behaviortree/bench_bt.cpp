// BehaviorTree.CPP 4.10 doing the work of YALTA's BM_SequenceOfAtomicActions and
// BM_EndEventInAParOfRunningBranches (tests/bench/bench_interpreter.cpp), for the
// comparison in the README's Performance section. Not part of the build: BehaviorTree.CPP
// is no Debian package. Built by hand against a BehaviorTree.CPP 4.10.0 build (static,
// Release, -O2, no Groot, no SQLite), outside this repository:
//   g++ -O2 -std=c++17 -I$BT/include bench_bt.cpp $BT/build/libbehaviortree_cpp.a \
//       $BT/build/3rdparty/*/lib*.a -lbenchmark -lpthread -ldl -o bench_bt
// Each action asks its precondition (output "pre"), gets "ok", starts ("start"), gets
// "end", reports its effects ("effet"): 3 outputs and 2 answers per action, one tick
// (tickExactlyOnce: tickOnce waits on the tree's wake-up signal) per YALTA reaction, the
// tree made inside the timed loop from the registered XML, as YALTA's interpreter is made
// from the analysed program.
#include <behaviortree_cpp/bt_factory.h>
#include <benchmark/benchmark.h>
#include <string>
#include <vector>

namespace {

struct Signal {
    std::string subject;
    std::string word;
};

struct Environment {
    std::vector<Signal> outputs;
    std::vector<Signal> answers;
    bool answered(const std::string &subject, const char *word) const {
        for (const Signal &s : answers)
            if (s.subject == subject && s.word == word)
                return true;
        return false;
    }
    void answerOutputs() {
        answers.clear();
        for (const Signal &s : outputs) {
            if (s.word == "pre")
                answers.push_back({s.subject, "ok"});
            else if (s.word == "start")
                answers.push_back({s.subject, "end"});
        }
        outputs.clear();
    }
};

Environment *g_env = nullptr;

class Step : public BT::StatefulActionNode {
public:
    Step(const std::string &name, const BT::NodeConfig &config)
        : BT::StatefulActionNode(name, config) {}
    static BT::PortsList providedPorts() { return {}; }
    BT::NodeStatus onStart() override {
        g_env->outputs.push_back({name(), "pre"});
        m_running = false;
        return BT::NodeStatus::RUNNING;
    }
    BT::NodeStatus onRunning() override {
        if (!m_running && g_env->answered(name(), "ok")) {
            g_env->outputs.push_back({name(), "start"});
            m_running = true;
            return BT::NodeStatus::RUNNING;
        }
        if (m_running && g_env->answered(name(), "end")) {
            g_env->outputs.push_back({name(), "effet"});
            return BT::NodeStatus::SUCCESS;
        }
        return BT::NodeStatus::RUNNING;
    }
    void onHalted() override {}

private:
    bool m_running = false;
};

std::string sequenceXml(int actions) {
    std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Sequence>";
    for (int i = 0; i < actions; ++i)
        xml += "<Step name=\"a" + std::to_string(i) + "\"/>";
    return xml + "</Sequence></BehaviorTree></root>";
}

void BM_BtSequenceOfAtomicActions(benchmark::State &state) {
    BT::BehaviorTreeFactory factory;
    factory.registerNodeType<Step>("Step");
    factory.registerBehaviorTreeFromText(sequenceXml(static_cast<int>(state.range(0))));
    Environment env;
    g_env = &env;
    for (auto _ : state) {
        BT::Tree tree = factory.createTree("Main");
        env.outputs.clear();
        env.answers.clear();
        BT::NodeStatus status = BT::NodeStatus::RUNNING;
        while (status == BT::NodeStatus::RUNNING) {
            status = tree.tickExactlyOnce();
            env.answerOutputs();
        }
    }
    state.counters["ns_per_action"] = benchmark::Counter(
        static_cast<double>(state.range(0)) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// A parallel node of `branches` branches, each a sequence of two steps; every first step
// running, then one branch's step gets its end per tick.
std::string parXml(int branches) {
    std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><Parallel "
                      "success_count=\"-1\" failure_count=\"1\">";
    for (int b = 0; b < branches; ++b)
        xml += "<Sequence><Step name=\"a" + std::to_string(b) + "_0\"/><Step name=\"a"
               + std::to_string(b) + "_1\"/></Sequence>";
    return xml + "</Parallel></BehaviorTree></root>";
}

void BM_BtEndEventInAParOfRunningBranches(benchmark::State &state) {
    int branches = static_cast<int>(state.range(0));
    BT::BehaviorTreeFactory factory;
    factory.registerNodeType<Step>("Step");
    factory.registerBehaviorTreeFromText(parXml(branches));
    Environment env;
    g_env = &env;
    std::vector<std::string> names;
    for (int b = 0; b < branches; ++b)
        names.push_back("a" + std::to_string(b) + "_0");
    for (auto _ : state) {
        state.PauseTiming();
        BT::Tree tree = factory.createTree("Main");
        env.outputs.clear();
        env.answers.clear();
        tree.tickExactlyOnce(); // every first step asks
        env.answerOutputs();    // ok to all
        tree.tickExactlyOnce(); // every first step runs
        env.outputs.clear();
        env.answers.clear();
        state.ResumeTiming();
        for (int b = 0; b < branches; ++b) {
            env.answers.assign(1, Signal{names[static_cast<std::size_t>(b)], "end"});
            tree.tickExactlyOnce();
        }
    }
    state.counters["us_per_end_event"] =
        benchmark::Counter(static_cast<double>(branches) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

} // namespace

BENCHMARK(BM_BtSequenceOfAtomicActions)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BtEndEventInAParOfRunningBranches)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

namespace {
void BM_BtCreateTreeOnly(benchmark::State &state) {
    BT::BehaviorTreeFactory factory;
    factory.registerNodeType<Step>("Step");
    factory.registerBehaviorTreeFromText(sequenceXml(static_cast<int>(state.range(0))));
    for (auto _ : state) {
        BT::Tree tree = factory.createTree("Main");
        benchmark::DoNotOptimize(tree.rootNode());
    }
    state.counters["ns_per_action"] = benchmark::Counter(
        static_cast<double>(state.range(0)) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
} // namespace
BENCHMARK(BM_BtCreateTreeOnly)->Arg(1000)->Unit(benchmark::kMillisecond);
