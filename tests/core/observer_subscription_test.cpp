// Several observers on the interpreter and the controller, each a subscription that ends
// when its handle goes (issue 15, item 3): the list itself, the interpreter's statuses,
// and a second trace writer on the controller that writes the run's trace byte for byte.

#include "control/controller.h"
#include "control/embedded_run.h"
#include "control/trace_writer.h"
#include "kb/world_file.h"
#include "test_support.h"
#include "util/observer_list.h"

#include <gtest/gtest.h>
#include <sstream>

using namespace yalta;
using namespace yalta::test;

namespace {

struct Counter {
    int heard = 0;
};

std::shared_ptr<lang::Program> checkedPlan(const std::filesystem::path &path) {
    lang::Analysis analysis = lang::analyze(readText(path));
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics)) << describe(analysis.diagnostics);
    return std::make_shared<lang::Program>(analysis.program);
}

struct StatusLog : exec::InterpreterObserver {
    std::vector<std::string> changes;
    void statusChanged(const std::string &id, exec::NodeStatus status) override {
        changes.push_back(id + " " + exec::statusName(status));
    }
};

// The report's §4.1 plan against the embedded world, driven as the monitor drives it.
class ObservedRun : public testing::Test {
protected:
    void SetUp() override {
        Result<kb::WorldFile> file = kb::readWorldFile(control::defaultWorldText());
        ASSERT_TRUE(file) << file.error();
        m_file = std::move(file).value();
        m_world = std::make_unique<world::World>(m_file.kb, m_file.faults);
        m_controller = std::make_unique<control::Controller>(
            checkedPlan(sourceDir() / "plans/connecteurs.yalta"), m_file.kb, *m_world, nullptr,
            m_trace, control::Controller::Options{});
    }
    // Advances n times, or until nothing can happen without the operator.
    void advance(int n) {
        for (int i = 0; i < n; ++i)
            if (m_controller->advance() == control::Controller::Advance::Idle)
                return;
    }

    std::ostringstream m_out;
    control::TraceWriter m_trace{m_out};
    kb::WorldFile m_file;
    std::unique_ptr<world::World> m_world;
    std::unique_ptr<control::Controller> m_controller;
};

} // namespace

TEST(ObserverList, everyObserverHearsUntilItsHandleGoes) {
    ObserverList<Counter> list;
    Counter a, b;
    Subscription first = list.subscribe(a);
    {
        Subscription second = list.subscribe(b);
        list.notify([](Counter &c) { ++c.heard; });
    }
    list.notify([](Counter &c) { ++c.heard; });
    first.reset();
    list.notify([](Counter &c) { ++c.heard; });
    EXPECT_EQ(a.heard, 2);
    EXPECT_EQ(b.heard, 1);
    EXPECT_TRUE(list.empty());
    EXPECT_FALSE(first.active());
}

TEST(ObserverList, aSubscriptionEndedDuringANotificationIsSkippedAndANewOneHearsTheNext) {
    ObserverList<Counter> list;
    Counter a, b, c;
    Subscription first = list.subscribe(a);
    Subscription second = list.subscribe(b);
    Subscription third;
    list.notify([&](Counter &counter) {
        ++counter.heard;
        if (&counter == &a) {
            second.reset();            // b is not called in this round
            third = list.subscribe(c); // c hears only the next round
        }
    });
    EXPECT_EQ(a.heard, 1);
    EXPECT_EQ(b.heard, 0);
    EXPECT_EQ(c.heard, 0);
    list.notify([](Counter &counter) { ++counter.heard; });
    EXPECT_EQ(a.heard, 2);
    EXPECT_EQ(b.heard, 0);
    EXPECT_EQ(c.heard, 1);
}

TEST(ObserverList, aHandleThatOutlivesItsListEndsNothing) {
    Counter a;
    Subscription survivor;
    {
        ObserverList<Counter> list;
        survivor = list.subscribe(a);
    }
    EXPECT_TRUE(survivor.active());
    survivor.reset(); // the list is gone: nothing to remove, and no crash
    EXPECT_FALSE(survivor.active());
}

TEST_F(ObservedRun, aSecondTraceWriterWritesTheRunsTraceByteForByte) {
    std::ostringstream second;
    control::TraceWriter secondTrace(second);
    Subscription subscription = m_controller->observe(secondTrace);
    advance(100000);
    ASSERT_TRUE(m_controller->completed());
    m_trace.flush();
    secondTrace.flush();
    EXPECT_GT(m_out.str().size(), 1000u);
    EXPECT_EQ(second.str(), m_out.str());
}

TEST_F(ObservedRun, aTraceWriterWhoseHandleWentWritesAStrictPrefixOfTheTrace) {
    std::ostringstream partial;
    control::TraceWriter partialTrace(partial);
    Subscription subscription = m_controller->observe(partialTrace);
    advance(20);
    subscription.reset();
    advance(100000);
    ASSERT_TRUE(m_controller->completed());
    m_trace.flush();
    partialTrace.flush();
    ASSERT_FALSE(partial.str().empty());
    EXPECT_LT(partial.str().size(), m_out.str().size());
    EXPECT_EQ(m_out.str().compare(0, partial.str().size(), partial.str()), 0);
}

TEST_F(ObservedRun, twoStatusObserversHearTheSameChangesUntilOneHandleGoes) {
    StatusLog diagram, window;
    Subscription forDiagram = m_controller->observeInterpreters(diagram);
    Subscription forWindow = m_controller->observeInterpreters(window);
    advance(20);
    ASSERT_FALSE(diagram.changes.empty());
    EXPECT_EQ(window.changes, diagram.changes);
    const std::size_t heardBefore = window.changes.size();
    forWindow.reset();
    advance(100000);
    ASSERT_TRUE(m_controller->completed());
    EXPECT_EQ(window.changes.size(), heardBefore);
    EXPECT_GT(diagram.changes.size(), heardBefore);
}
