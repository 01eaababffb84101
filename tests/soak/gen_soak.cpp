// The generated-plan soak (issue 13): runs every oracle of tests/gen on seeds FROM..FROM+N-1
// and prints the counts: plans, steps, checkpoints resumed, faults by oracle, and each
// failing seed's reproducer (to stderr, or to --out FILE).
//
//   yalta_gen_soak [--seeds N] [--from S] [--quick] [--out FILE] [--trace] [--write DIR]
//
// --quick resumes at three steps of each run instead of every one; --trace prints each
// seed's uninterrupted trace after its reproducer; --write DIR writes each seed's plan and
// script as DIR/SEED.yalta and DIR/SEED.env, for `yalta`. Exit 1 if a seed failed.

#include "case_runner.h"
#include "oracles.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

using namespace yalta;

int main(int argc, char **argv) {
    long long seeds = 20000;
    long long from = 1;
    std::string outPath;
    gen::CaseOptions options;
    bool showTrace = false;
    std::string writeDir;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--seeds" && i + 1 < argc)
            seeds = std::atoll(argv[++i]);
        else if (arg == "--from" && i + 1 < argc)
            from = std::atoll(argv[++i]);
        else if (arg == "--out" && i + 1 < argc)
            outPath = argv[++i];
        else if (arg == "--quick")
            options.resumeEveryStep = false;
        else if (arg == "--trace")
            showTrace = true;
        else if (arg == "--write" && i + 1 < argc)
            writeDir = argv[++i];
        else {
            std::cerr << "usage: yalta_gen_soak [--seeds N] [--from S] [--quick] [--out FILE] "
                         "[--trace]\n";
            return 2;
        }
    }
    std::ofstream file;
    if (!outPath.empty())
        file.open(outPath);
    std::ostream &out = outPath.empty() ? std::cerr : file;
    auto begin = std::chrono::steady_clock::now();
    long long plans = 0, steps = 0, resumed = 0, failedSeeds = 0;
    std::map<std::string, long long> faults, byKind, outcomes;
    std::map<std::string, long long> firstSeed;
    for (long long seed = from; seed < from + seeds; ++seed) {
        gen::CaseReport r =
            gen::checkCase(gen::generateCase(static_cast<std::uint64_t>(seed)), options);
        ++plans;
        steps += r.steps;
        resumed += r.resumed;
        ++byKind[gen::caseKindName(r.generated.kind)];
        ++outcomes[r.outcome];
        if (!writeDir.empty()) {
            std::string base = writeDir + "/" + std::to_string(seed);
            std::ofstream(base + ".yalta") << r.generated.plan;
            std::ofstream(base + ".env") << r.generated.script;
        }
        if (showTrace)
            out << "==== TRACE seed " << seed << "\n"
                << gen::reproducer(r) << gen::runCase(gen::requestFor(r.generated)).trace;
        if (r.faults.empty())
            continue;
        ++failedSeeds;
        for (const gen::Fault &f : r.faults) {
            ++faults[f.oracle];
            firstSeed.try_emplace(f.oracle, seed);
        }
        out << "==== FAIL " << gen::reproducer(r) << "\n";
    }
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::cout << "seeds " << from << ".." << from + seeds - 1 << ": " << plans << " plans (";
    for (const auto &[kind, n] : byKind)
        std::cout << kind << " " << n << " ";
    std::cout << "), " << steps << " steps, " << resumed << " checkpoints resumed, " << seconds
              << " s\noutcomes:";
    for (const auto &[o, n] : outcomes)
        std::cout << " " << o << " " << n;
    std::cout << "\nfailing seeds: " << failedSeeds << "\nfaults by oracle:\n";
    for (const std::string &oracle : gen::oracleNames())
        std::cout << "  " << oracle << ": " << faults[oracle]
                  << (faults[oracle] ? " (first seed " + std::to_string(firstSeed[oracle]) + ")"
                                     : "")
                  << "\n";
    return failedSeeds ? 1 : 0;
}
