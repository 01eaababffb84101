#pragma once

// A controller over a simulated world with no window, for the tests of the parts of a run
// (RunClock, OperatorCommands, Teleoperation, KbEdits): the plan checked, the world read
// from its text, and an observer that records what the controller reports.

#include "control/controller.h"
#include "kb/world_file.h"
#include "lang/analysis.h"
#include "world/world.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace yalta::monitor::test {

struct RecordingObserver : control::ControllerObserver {
    void reaction(long long,
                  double,
                  const std::vector<exec::Signal> &,
                  const exec::Reaction &) override {
        ++reactions;
    }
    void operatorInput(double, const exec::Signal &input) override {
        inputs.push_back(exec::toText(input));
    }
    void operatorEdit(double, const std::string &what) override { edits.push_back(what); }

    int reactions = 0;
    std::vector<std::string> inputs;
    std::vector<std::string> edits;
};

class ControllerRig {
public:
    ControllerRig(const std::string &plan, const std::string &world) {
        lang::Analysis analysis = lang::analyze(plan);
        EXPECT_FALSE(lang::hasErrors(analysis.diagnostics));
        program = std::make_shared<lang::Program>(analysis.program);
        Result<kb::WorldFile> read = kb::readWorldFile(world);
        EXPECT_TRUE(read) << (read ? "" : read.error());
        if (read)
            file = std::move(read).value();
        simulated = std::make_unique<world::World>(file.kb, file.faults);
        controller = std::make_unique<control::Controller>(
            program, file.kb, *simulated, nullptr, observer, control::Controller::Options{});
    }

    std::shared_ptr<lang::Program> program;
    kb::WorldFile file;
    std::unique_ptr<world::World> simulated;
    RecordingObserver observer;
    std::unique_ptr<control::Controller> controller;
};

} // namespace yalta::monitor::test
