// The inference engine (control.md §2): preconditions and their reasons, effects in order,
// rules scoped to the running action, rising-edge firing, every effect kind, read-sets.

#include "kb/inference_engine.h"
#include "lang/parser.h"

#include <gtest/gtest.h>

using namespace yalta;
using expr::Value;
using kb::ControlRequest;
using kb::RequestKind;

namespace {

const char *const kPlan = R"(
(relation free 1) (relation holds 2) (relation low 1)
(condition charged (> *battery limit))
(condition armFree (free who))
(condition odd (+ *battery 1))
(class grab (kind atomic) (params arm obj) (duration 1 3)
  (pre (free arm) (< (dist arm obj) 0.5) (> *battery 20))
  (rule lowBattery (when (< *battery 10)) (then (alarm "battery low") (stop)))
  (effects (del (free arm)) (add (holds arm obj)) (set *battery (- *battery 5))))
(class follow (kind continuous) (params arm)
  (rule everything (when (> *level 5))
    (then (add (low arm)) (del (free arm)) (set *seen arm) (alarm "high") (stop) (end)
          (backup rescue) (interrupt))))
(class count (kind atomic) (effects (set *n 1) (set *n (+ *n 1)) (set *n (* *n 10))))
(class typo (kind atomic) (params arm) (pre (> arm 3)))
(class hot (kind atomic) (rule warm (when (> *bras1.temperature 100)) (then (alarm "hot"))))
(class ping (kind atomic)
  (rule up (when (= *x 0)) (then (set *x 1)))
  (rule reset (when (= *y 1)) (then (set *x 0) (set *y 0)))
  (rule mark (when (and (= *x 1) (= *y 0))) (then (set *y 1))))
(class chain (kind atomic)
  (rule first (when (= *a 1)) (then (set *b 1)))
  (rule second (when (= *b 1)) (then (alarm "second"))))
(class sum (kind atomic) (rule big (when (> (+ *p *q) 1)) (then (alarm "big"))))
(class broken (kind atomic) (rule bad (when (< *label 1)) (then (alarm "never"))))
(class grip (kind atomic) (params arm) (rule held (when (holds arm "male")) (then (alarm "grip held"))))
(rule planWide (when (< *battery limit)) (then (alarm "plan-wide")))
(plan p (params (limit 15)) (seq nothing))
)";

// Gives *OBJ.temperature, settable by the test.
class Thermometer : public kb::SensorSource {
public:
    bool provides(const std::string &, const std::string &q) const override {
        return q == "temperature";
    }
    std::optional<Value> sense(const std::string &, const std::string &q) const override {
        if (q != "temperature")
            return std::nullopt;
        return degrees;
    }
    double degrees = 20.0;
};

class InferenceTest : public testing::Test {
protected:
    void SetUp() override {
        lang::ParseResult parsed = lang::parse(kPlan);
        ASSERT_TRUE(parsed.diagnostics.empty());
        program = std::move(parsed.program);
        ASSERT_TRUE(kb.defineClass("thing", "", {}));
        ASSERT_TRUE(kb.createObject("bras1", "thing", {{"position", expr::Vec3{0, 0, 0}}}));
        ASSERT_TRUE(kb.createObject("male", "thing", {{"position", expr::Vec3{0.3, 0, 0}}}));
        ASSERT_TRUE(kb.createObject("far", "thing", {{"position", expr::Vec3{3, 0, 0}}}));
        ASSERT_TRUE(kb.addFact({"free", {std::string("bras1")}}));
        ASSERT_TRUE(kb.setValue("battery", 50.0));
        ASSERT_TRUE(kb.setValue("label", std::string("x")));
        kb.setSensorSource(&thermometer);
        engine = std::make_unique<kb::InferenceEngine>(program, kb);
    }

    static kb::ActionInstance instance(std::string path,
                                       std::string cls,
                                       std::string arm = "bras1",
                                       std::string obj = "male") {
        return {
            std::move(path), std::move(cls), {{"arm", std::move(arm)}, {"obj", std::move(obj)}}};
    }
    std::vector<ControlRequest> set(const std::string &path, Value v) {
        EXPECT_TRUE(kb.setValue(path, std::move(v)));
        return engine->evaluate();
    }
    static std::vector<std::string> alarms(const std::vector<ControlRequest> &requests) {
        std::vector<std::string> texts;
        for (const ControlRequest &r : requests)
            if (r.kind == RequestKind::Alarm)
                texts.push_back(r.text);
        return texts;
    }

    lang::Program program;
    kb::KnowledgeBase kb;
    Thermometer thermometer;
    std::unique_ptr<kb::InferenceEngine> engine;
};

using Texts = std::vector<std::string>;

} // namespace

TEST_F(InferenceTest, preconditionsHoldWithTheInstanceParameters) {
    Status ok = engine->checkPreconditions(instance("g", "grab"));
    EXPECT_TRUE(ok) << ok.error();
}

TEST_F(InferenceTest, theFirstFailingPreconditionIsTheReason) {
    EXPECT_EQ(engine->checkPreconditions(instance("g", "grab", "bras2")).error(),
              "precondition (free arm) does not hold");
    EXPECT_EQ(engine->checkPreconditions(instance("g", "grab", "bras1", "far")).error(),
              "precondition (< (dist arm obj) 0.5) does not hold");
    ASSERT_TRUE(kb.setValue("battery", 5.0));
    EXPECT_EQ(engine->checkPreconditions(instance("g", "grab")).error(),
              "precondition (> *battery 20) does not hold");
}

TEST_F(InferenceTest, aPreconditionThatCannotBeEvaluatedSaysWhy) {
    EXPECT_EQ(engine->checkPreconditions(instance("t", "typo")).error(),
              "precondition (> arm 3) cannot be evaluated: '>' needs a number, found a string "
              "bras1");
    EXPECT_EQ(engine->checkPreconditions({"t", "typo", {{"arm", Value{}}}}).error(),
              "precondition (> arm 3) cannot be evaluated: unknown parameter 'arm'");
    EXPECT_EQ(engine->checkPreconditions({"t", "nosuch", {}}).error(), "unknown class 'nosuch'");
}

TEST_F(InferenceTest, conditionsAreAnsweredWithTheParametersInForce) {
    EXPECT_TRUE(engine->checkCondition("charged", {{"limit", 20.0}}).value());
    EXPECT_FALSE(engine->checkCondition("charged", {{"limit", 60.0}}).value());
    EXPECT_TRUE(engine->checkCondition("armFree", {{"who", std::string("bras1")}}).value());
    EXPECT_FALSE(engine->checkCondition("armFree", {{"who", std::string("bras2")}}).value());
    EXPECT_TRUE(engine->checkCondition("T", {}).value());
    EXPECT_EQ(engine->checkCondition("charged", {}).error(),
              "condition charged cannot be evaluated: unknown parameter 'limit'");
    EXPECT_EQ(engine->checkCondition("odd", {}).error(), "condition odd is not a truth value: 51");
    EXPECT_EQ(engine->checkCondition("nope", {}).error(), "unknown condition 'nope'");
}

TEST_F(InferenceTest, effectsApplyInOrder) {
    EXPECT_TRUE(engine->applyEffects({"c", "count", {}}).empty());
    EXPECT_EQ(kb.read("n"), Value(20.0)); // ((1) + 1) * 10: in order
    EXPECT_TRUE(engine->applyEffects(instance("g", "grab")).empty());
    EXPECT_FALSE(kb.hasFact({"free", {std::string("bras1")}}));
    EXPECT_TRUE(kb.hasFact({"holds", {std::string("bras1"), std::string("male")}}));
    EXPECT_EQ(kb.read("battery"), Value(45.0));
}

TEST_F(InferenceTest, aRuleFiresOnTheRisingEdgeOnly) {
    engine->activate(instance("g", "grab"));
    EXPECT_TRUE(engine->evaluate().empty());
    // The plan-wide rule (*battery < 15) was declared first: it is evaluated first.
    EXPECT_EQ(alarms(set("battery", 5.0)), (Texts{"plan-wide", "battery low"}));
    EXPECT_TRUE(set("battery", 4.0).empty()); // still true: no new firing
    EXPECT_TRUE(set("battery", 50.0).empty());
    std::vector<ControlRequest> again = set("battery", 3.0);
    ASSERT_EQ(again.size(), 3u);
    EXPECT_EQ(again[2], (ControlRequest{RequestKind::Stop, "g", "lowBattery", ""}));
    ASSERT_EQ(engine->firings().size(), 4u);
    const kb::RuleFiring &firing = engine->firings()[3];
    EXPECT_EQ(firing.rule, "lowBattery");
    EXPECT_EQ(firing.action, "g");
    EXPECT_EQ(firing.values, (std::vector<std::pair<std::string, Value>>{{"battery", 3.0}}));
}

TEST_F(InferenceTest, classRulesAreActiveOnlyWhileTheirActionRuns) {
    ASSERT_TRUE(kb.setValue("battery", 12.0));
    EXPECT_EQ(alarms(engine->evaluate()), Texts{"plan-wide"}); // the plan's, always active
    EXPECT_TRUE(set("battery", 5.0).empty());                  // grab is not running
    engine->activate(instance("g", "grab"));
    // Already true when it starts: it fires at once.
    EXPECT_EQ(alarms(engine->evaluate()), Texts{"battery low"});
    engine->deactivate("g");
    EXPECT_TRUE(set("battery", 50.0).empty());
    EXPECT_EQ(alarms(set("battery", 5.0)), Texts{"plan-wide"}); // grab's rule is gone
    EXPECT_EQ(engine->firings().back().rule, "planWide");
    EXPECT_EQ(engine->activeRuleCount(), 1u);
}

TEST_F(InferenceTest, eachInstanceReadsItsOwnParameters) {
    engine->activate({"g1", "grip", {{"arm", std::string("bras1")}}});
    engine->activate({"g2", "grip", {{"arm", std::string("bras2")}}});
    EXPECT_TRUE(engine->evaluate().empty());
    ASSERT_TRUE(kb.addFact({"holds", {std::string("bras2"), std::string("male")}}));
    std::vector<ControlRequest> requests = engine->evaluate();
    ASSERT_EQ(requests.size(), 1u);
    EXPECT_EQ(requests[0], (ControlRequest{RequestKind::Alarm, "g2", "held", "grip held"}));
    EXPECT_EQ(engine->firings().back().facts,
              (std::vector<std::pair<std::string, bool>>{{"(holds \"bras2\" \"male\")", true}}));
}

TEST_F(InferenceTest, everyEffectKind) {
    engine->activate({"f", "follow", {{"arm", std::string("bras1")}}});
    std::vector<ControlRequest> requests = set("level", 9.0);
    EXPECT_EQ(requests, (std::vector<ControlRequest>{
                            {RequestKind::Alarm, "f", "everything", "high"},
                            {RequestKind::Stop, "f", "everything", ""},
                            {RequestKind::End, "f", "everything", ""},
                            {RequestKind::Backup, "f", "everything", "rescue"},
                            {RequestKind::Interrupt, "f", "everything", ""},
                        }));
    EXPECT_TRUE(kb.hasFact({"low", {std::string("bras1")}}));
    EXPECT_FALSE(kb.hasFact({"free", {std::string("bras1")}}));
    EXPECT_EQ(kb.read("seen"), Value(std::string("bras1")));
}

TEST_F(InferenceTest, aRuleIsEvaluatedOnlyWhenWhatItReadChanged) {
    engine->activate(instance("g", "grab"));
    engine->evaluate();
    std::size_t before = engine->evaluationCount();
    set("unrelated", 1.0);
    engine->tick(); // reads no sensor
    EXPECT_EQ(engine->evaluationCount(), before);
    set("battery", 49.0); // read by lowBattery and planWide
    EXPECT_EQ(engine->evaluationCount(), before + 2);
}

TEST_F(InferenceTest, theReadSetFollowsWhatTheLastEvaluationRead) {
    engine->activate({"s", "sum", {}});
    // *p has no value: the evaluation stops there, before reading *q.
    EXPECT_EQ(alarms(engine->evaluate()), Texts{"rule big cannot be evaluated: no value for *p"});
    std::size_t before = engine->evaluationCount();
    set("q", 0.25);
    EXPECT_EQ(engine->evaluationCount(), before);
    EXPECT_TRUE(set("p", 0.5).empty()); // now it reads both: 0.75 is not > 1
    EXPECT_EQ(engine->evaluationCount(), before + 1);
    EXPECT_EQ(alarms(set("q", 2.0)), Texts{"big"});
    EXPECT_EQ(engine->evaluationCount(), before + 2);
}

TEST_F(InferenceTest, sensorRulesAreEvaluatedAtEveryTick) {
    engine->activate({"h", "hot", {}});
    EXPECT_TRUE(engine->evaluate().empty());
    std::size_t before = engine->evaluationCount();
    thermometer.degrees = 150.0; // no KB change: only a tick can see it
    EXPECT_TRUE(engine->evaluate().empty());
    EXPECT_EQ(alarms(engine->tick()), Texts{"hot"});
    EXPECT_TRUE(engine->tick().empty());
    EXPECT_EQ(engine->evaluationCount(), before + 2);
}

TEST_F(InferenceTest, firingsThatChangeTheKbAreFollowedInTheSameEvaluation) {
    engine->activate({"c", "chain", {}});
    engine->evaluate();
    EXPECT_EQ(alarms(set("a", 1.0)), Texts{"second"});
}

TEST_F(InferenceTest, rulesThatFireEachOtherForeverAreStoppedWithAnAlarm) {
    ASSERT_TRUE(kb.setValue("x", 0.0));
    ASSERT_TRUE(kb.setValue("y", 0.0));
    engine->activate({"p", "ping", {}});
    std::vector<std::string> texts = alarms(engine->evaluate());
    EXPECT_EQ(texts, Texts{"rules keep firing each other: evaluation stopped after 100 rounds"});
}

TEST_F(InferenceTest, aRuleThatCannotBeEvaluatedIsOneAlarmNotACrash) {
    engine->activate({"b", "broken", {}});
    EXPECT_EQ(alarms(engine->evaluate()),
              Texts{"rule bad cannot be evaluated: '<' needs a number, found a string x"});
    EXPECT_TRUE(set("label", std::string("y")).empty()); // still an error: no new alarm
    EXPECT_TRUE(engine->firings().empty());
}
