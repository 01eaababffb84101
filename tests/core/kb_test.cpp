// The knowledge base (control.md §1): classes and inheritance, objects, containment, facts,
// variables, sensors, the history of changes and its observers, and expressions over it.

#include "expr/evaluator.h"
#include "kb/knowledge_base.h"
#include "lang/parser.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace yalta;
using expr::Value;
using expr::Vec3;
using kb::ChangeKind;
using kb::Fact;
using kb::KnowledgeBase;

namespace {

// Two classes deep, one arm and one connector in a cell.
void fill(KnowledgeBase &kb) {
    ASSERT_TRUE(kb.defineClass("body", "", {{"mass", 1.0}, {"colour", std::string("grey")}}));
    ASSERT_TRUE(kb.defineClass("arm", "body", {{"speed", 0.2}, {"effector", true}}));
    ASSERT_TRUE(kb.defineClass("room", "", {}));
    ASSERT_TRUE(kb.createObject("cell", "room", {}));
    ASSERT_TRUE(kb.createObject("bras1", "arm", {{"position", Vec3{0, 0, 0}}, {"speed", 0.3}}));
    ASSERT_TRUE(kb.createObject("male", "body", {{"position", Vec3{0.5, 0.2, 0}}}));
}

// Answers *OBJ.temperature with a counter that grows at each read.
class CountingSensor : public kb::SensorSource {
public:
    bool provides(const std::string &, const std::string &quantity) const override {
        return quantity == "temperature";
    }
    std::optional<Value> sense(const std::string &, const std::string &quantity) const override {
        if (quantity != "temperature")
            return std::nullopt;
        return static_cast<double>(++reads);
    }
    mutable int reads = 0;
};

class Recorder : public kb::KbObserver {
public:
    void changed(const kb::Change &change) override { seen.push_back(change); }
    std::vector<kb::Change> seen;
};

Result<Value> eval(const KnowledgeBase &kb, const std::string &expression) {
    lang::ParseResult parsed = lang::parse("(condition c " + expression + ")");
    EXPECT_TRUE(parsed.diagnostics.empty()) << expression;
    return expr::evaluate(parsed.program.conditions.at(0).expr, expr::EvalScope{}, kb);
}

} // namespace

TEST(KnowledgeBase, attributesAreOwnThenClassThenParentClass) {
    KnowledgeBase kb;
    fill(kb);
    EXPECT_EQ(kb.read("bras1.speed"), Value(0.3));                  // its own
    EXPECT_EQ(kb.read("bras1.effector"), Value(true));              // its class's
    EXPECT_EQ(kb.read("bras1.colour"), Value(std::string("grey"))); // the parent class's
    EXPECT_EQ(kb.read("male.speed"), std::nullopt);                 // not in its classes
    EXPECT_TRUE(kb.isA("bras1", "body"));
    EXPECT_FALSE(kb.isA("male", "arm"));
}

TEST(KnowledgeBase, classesAndObjectsRefuseWhatWouldBreakThem) {
    KnowledgeBase kb;
    fill(kb);
    EXPECT_FALSE(kb.defineClass("arm", "", {}));         // exists
    EXPECT_FALSE(kb.defineClass("gripper", "hand", {})); // unknown parent
    EXPECT_FALSE(kb.createObject("bras1", "arm", {}));   // exists
    EXPECT_FALSE(kb.createObject("x", "robot", {}));     // unknown class
    EXPECT_FALSE(kb.createObject("a.b", "arm", {}));     // a dot joins paths
    EXPECT_FALSE(kb.destroyClass("body"));               // parent of arm
    EXPECT_FALSE(kb.destroyClass("room"));               // cell is one
    EXPECT_TRUE(kb.destroyObject("cell"));
    EXPECT_TRUE(kb.destroyClass("room"));
    EXPECT_EQ(kb.findClass("room"), nullptr);
}

TEST(KnowledgeBase, containsIsATreeWithoutCycles) {
    KnowledgeBase kb;
    fill(kb);
    ASSERT_TRUE(kb.createObject("table", "body", {}));
    ASSERT_TRUE(kb.setContainer("table", "cell"));
    ASSERT_TRUE(kb.setContainer("male", "table"));
    EXPECT_TRUE(kb.isInside("male", "cell"));
    EXPECT_EQ(kb.findObject("cell")->contains, std::vector<std::string>{"table"});
    EXPECT_FALSE(kb.setContainer("cell", "male")); // would be a cycle
    EXPECT_FALSE(kb.setContainer("cell", "cell"));
    EXPECT_FALSE(kb.destroyObject("table")); // still contains male
    // Moving male: it leaves the table, so it is in one container only.
    ASSERT_TRUE(kb.setContainer("male", "cell"));
    EXPECT_EQ(kb.findObject("table")->contains, std::vector<std::string>{});
    EXPECT_EQ(kb.findObject("cell")->contains, (std::vector<std::string>{"table", "male"}));
    EXPECT_TRUE(kb.destroyObject("male"));
    EXPECT_EQ(kb.findObject("cell")->contains, std::vector<std::string>{"table"});
}

TEST(KnowledgeBase, factsAreASetOfTypedTuples) {
    KnowledgeBase kb;
    Fact holds{"holds", {std::string("bras1"), std::string("male")}};
    ASSERT_TRUE(kb.addFact(holds));
    ASSERT_TRUE(kb.addFact(holds));
    EXPECT_EQ(kb.facts().size(), 1u);
    EXPECT_EQ(kb.holds("holds", {std::string("bras1"), std::string("male")}), true);
    EXPECT_EQ(kb.holds("holds", {std::string("male"), std::string("bras1")}), false);
    // "7" is not 7.
    ASSERT_TRUE(kb.addFact({"count", {7.0}}));
    EXPECT_EQ(kb.holds("count", {std::string("7")}), false);
    ASSERT_TRUE(kb.delFact(holds));
    EXPECT_FALSE(kb.hasFact(holds));
    EXPECT_EQ(kb::factText(holds), "(holds \"bras1\" \"male\")");
    // Only the real add and del are changes.
    EXPECT_EQ(kb.history().size(), 3u);
}

TEST(KnowledgeBase, variablesAndAttributesAreWrittenByPath) {
    KnowledgeBase kb;
    fill(kb);
    ASSERT_TRUE(kb.setValue("battery", 100.0));
    ASSERT_TRUE(kb.setValue("bras1.colour", std::string("red")));
    EXPECT_EQ(kb.read("battery"), Value(100.0));
    EXPECT_EQ(kb.read("bras1.colour"), Value(std::string("red")));
    EXPECT_EQ(kb.read("male.colour"), Value(std::string("grey"))); // the default stays
    EXPECT_FALSE(kb.setValue("ghost.colour", 1.0));
    EXPECT_FALSE(kb.setValue("bras1.a.b", 1.0));
    EXPECT_EQ(kb.acquire("nothing").error(), "no value for *nothing");
    EXPECT_EQ(kb.acquire("ghost.position").error(), "no object 'ghost' for *ghost.position");
}

TEST(KnowledgeBase, sensorsAreComputedOnEachReadAndCannotBeWritten) {
    KnowledgeBase kb;
    fill(kb);
    CountingSensor sensor;
    EXPECT_EQ(kb.read("bras1.temperature"), std::nullopt);
    kb.setSensorSource(&sensor);
    EXPECT_EQ(kb.read("bras1.temperature"), Value(1.0));
    EXPECT_EQ(kb.acquire("bras1.temperature").value(), Value(2.0));
    EXPECT_TRUE(kb.isSensor("bras1.temperature"));
    EXPECT_FALSE(kb.isSensor("bras1.speed"));
    EXPECT_FALSE(kb.setValue("bras1.temperature", 3.0));
    EXPECT_EQ(kb.read("ghost.temperature"), std::nullopt); // no such object
}

TEST(KnowledgeBase, everyChangeIsInTheHistoryWithItsTimeAndToldToObservers) {
    KnowledgeBase kb;
    fill(kb);
    kb.clearHistory();
    Recorder recorder;
    kb.addObserver(&recorder);
    kb.setTime(1.5);
    ASSERT_TRUE(kb.setValue("bras1.position", Vec3{0.1, 0, 0}));
    ASSERT_TRUE(kb.setValue("bras1.position", Vec3{0.1, 0, 0})); // same value: no change
    kb.setTime(2.0);
    ASSERT_TRUE(kb.setValue("bras1.position", Vec3{0.2, 0, 0}));
    ASSERT_TRUE(kb.addFact({"free", {std::string("bras1")}}));
    ASSERT_TRUE(kb.createObject("female", "body", {}));
    ASSERT_TRUE(kb.destroyObject("female"));

    std::vector<kb::Change> position = kb.historyOf("bras1.position");
    ASSERT_EQ(position.size(), 2u);
    EXPECT_EQ(position[0].time, 1.5);
    EXPECT_EQ(position[0].before, Value(Vec3{0, 0, 0}));
    EXPECT_EQ(position[0].after, Value(Vec3{0.1, 0, 0}));
    EXPECT_EQ(position[1].time, 2.0);
    ASSERT_EQ(kb.history().size(), 5u);
    EXPECT_EQ(kb.history()[2].kind, ChangeKind::AddFact);
    EXPECT_EQ(kb.history()[2].subject, "(free \"bras1\")");
    EXPECT_EQ(kb.history()[3].kind, ChangeKind::CreateObject);
    EXPECT_EQ(kb.history()[4].kind, ChangeKind::DestroyObject);
    EXPECT_EQ(recorder.seen, std::vector<kb::Change>(kb.history().begin(), kb.history().end()));

    kb.removeObserver(&recorder);
    ASSERT_TRUE(kb.setValue("battery", 1.0));
    EXPECT_EQ(recorder.seen.size(), 5u);
}

TEST(KnowledgeBase, historyCapacityKeepsTheNewest) {
    KnowledgeBase kb;
    kb.setHistoryCapacity(2);
    for (int i = 0; i < 5; ++i)
        ASSERT_TRUE(kb.setValue("n", static_cast<double>(i)));
    ASSERT_EQ(kb.history().size(), 2u);
    EXPECT_EQ(kb.history().back().after, Value(4.0));
    EXPECT_EQ(kb.history().front().after, Value(3.0));
}

TEST(KnowledgeBaseExpressions, readPathsRelationsAttrAndDist) {
    KnowledgeBase kb;
    fill(kb);
    ASSERT_TRUE(kb.setValue("battery", 80.0));
    ASSERT_TRUE(kb.addFact({"holds", {std::string("bras1"), std::string("male")}}));
    EXPECT_EQ(eval(kb, "(> *battery 50)").value(), Value(true));
    EXPECT_EQ(eval(kb, "(holds \"bras1\" \"male\")").value(), Value(true));
    EXPECT_EQ(eval(kb, "(holds \"bras2\" \"male\")").value(), Value(false));
    EXPECT_EQ(eval(kb, "(attr \"bras1\" \"speed\")").value(), Value(0.3));
    Result<Value> d = eval(kb, "(dist \"bras1\" \"male\")");
    ASSERT_TRUE(d) << d.error();
    EXPECT_NEAR(std::get<double>(d.value()), std::sqrt(0.29), 1e-12);
}

TEST(KnowledgeBaseExpressions, runTimeTypeErrorsAreMessages) {
    KnowledgeBase kb;
    fill(kb);
    EXPECT_EQ(eval(kb, "(+ *bras1.colour 1)").error(), "'+' needs a number, found a string grey");
    EXPECT_EQ(eval(kb, "(< *missing 1)").error(), "no value for *missing");
    EXPECT_EQ(eval(kb, "(dist \"cell\" \"male\")").error(), "no position for 'cell'");
    EXPECT_EQ(eval(kb, "(/ 1 0)").error(), "division by zero");
}

TEST(KnowledgeBaseExpressions, receivedValuesStillCannotAnswerRelations) {
    lang::ParseResult parsed = lang::parse("(condition c (holds \"a\" \"b\"))");
    Result<Value> v =
        expr::evaluate(parsed.program.conditions.at(0).expr, expr::EvalScope{}, expr::DataValues{});
    EXPECT_EQ(v.error(), "relation 'holds' is answered by the knowledge base, not in a parameter");
}
