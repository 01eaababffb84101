// The world file (control.md §1): a round trip keeps the knowledge base and its faults, and
// every malformed file is refused whole with the JSON path of the offence and the reason.

#include "kb/world_file.h"

#include <gtest/gtest.h>

using namespace yalta;
using expr::Value;
using expr::Vec3;

namespace {

const char *const kWorld = R"({
  "classes": { "body": {}, "room": {}, "connector": { "parent": "body" },
               "arm": { "parent": "body", "attributes": { "speed": 0.2, "reach": 1.0 } } },
  "objects": { "cell":  { "class": "room", "contains": ["bras1", "table"] },
               "table": { "class": "body", "contains": ["male"] },
               "bras1": { "class": "arm", "effector": true, "position": [0, 0, 0],
                          "speed": 0.3, "reach": 1.0, "label": "left arm" },
               "male":  { "class": "connector", "position": [0.5, 0.2, 0] } },
  "facts":     [ ["free", "bras1"], ["present", "male"], ["slot", "male", 3] ],
  "variables": { "battery": 100, "ready": true },
  "faults":    [ {"at": 2.0, "effector": "bras1", "kind": "blocked", "for": 1.5},
                 {"at": 3.0, "effector": "bras1", "kind": "slip"} ]
})";

// The world with one replacement applied to its text.
std::string withChange(const std::string &from, const std::string &to) {
    std::string text = kWorld;
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

} // namespace

TEST(WorldFile, readsEverySection) {
    Result<kb::WorldFile> file = kb::readWorldFile(kWorld);
    ASSERT_TRUE(file) << file.error();
    const kb::KnowledgeBase &kb = file.value().kb;
    EXPECT_EQ(kb.read("bras1.position"), Value(Vec3{0, 0, 0}));
    EXPECT_EQ(kb.read("male.position"), Value(Vec3{0.5, 0.2, 0}));
    EXPECT_TRUE(kb.isA("male", "body"));
    EXPECT_TRUE(kb.isInside("male", "cell"));
    EXPECT_EQ(kb.holds("slot", {std::string("male"), 3.0}), true);
    EXPECT_EQ(kb.read("battery"), Value(100.0));
    EXPECT_EQ(kb.read("ready"), Value(true));
    EXPECT_TRUE(kb.history().empty()); // the file is the initial state
    ASSERT_EQ(file.value().faults.size(), 2u);
    EXPECT_EQ(file.value().faults[0], (kb::FaultSpec{2.0, "bras1", kb::FaultKind::Blocked, 1.5}));
    EXPECT_EQ(file.value().faults[1].kind, kb::FaultKind::Slip);
}

TEST(WorldFile, roundTripGivesTheSameKnowledgeBase) {
    Result<kb::WorldFile> first = kb::readWorldFile(kWorld);
    ASSERT_TRUE(first) << first.error();
    std::string saved = kb::writeWorldFile(first.value().kb, first.value().faults);
    Result<kb::WorldFile> second = kb::readWorldFile(saved);
    ASSERT_TRUE(second) << second.error() << "\n" << saved;
    EXPECT_TRUE(first.value().kb.sameContent(second.value().kb));
    EXPECT_EQ(first.value().faults, second.value().faults);
    EXPECT_EQ(kb::writeWorldFile(second.value().kb, second.value().faults), saved);
    // And a change is seen by the comparison.
    ASSERT_TRUE(second.value().kb.setValue("battery", 99.0));
    EXPECT_FALSE(first.value().kb.sameContent(second.value().kb));
}

TEST(WorldFile, onlyObjectsIsRequired) {
    Result<kb::WorldFile> file = kb::readWorldFile(R"({"objects": {}})");
    ASSERT_TRUE(file) << file.error();
    EXPECT_EQ(file.value().kb.objectCount(), 0u);
}

struct Malformed {
    const char *name;
    std::string text;
    std::string error;
};

class WorldFileRefuses : public testing::TestWithParam<Malformed> {};

TEST_P(WorldFileRefuses, withThePathAndTheReason) {
    Result<kb::WorldFile> file = kb::readWorldFile(GetParam().text);
    ASSERT_FALSE(file);
    EXPECT_EQ(file.error(), GetParam().error);
}

INSTANTIATE_TEST_SUITE_P(
    Cases,
    WorldFileRefuses,
    testing::Values(
        Malformed{"notAnObject", "[1, 2]", "/: expected an object, found an array"},
        Malformed{"noObjects", R"({"facts": []})", "/: missing key \"objects\""},
        Malformed{"unknownTopKey", withChange("\"facts\":", "\"fact\":"),
                  "/fact: unknown key (expected one of classes, objects, facts, variables, "
                  "faults, state)"},
        Malformed{"stateNotAnObject", withChange("\"facts\":", "\"state\": 1, \"facts\":"),
                  "/state: expected an object, found a number"},
        Malformed{"positionCoordinate", withChange("[0.5, 0.2, 0]", "[0.5, \"y\", 0]"),
                  "/objects/male/position/1: expected a number, found a string"},
        Malformed{"positionLength", withChange("[0.5, 0.2, 0]", "[0.5, 0.2]"),
                  "/objects/male/position: expected a vector of 3 numbers, found an array of 2"},
        Malformed{"positionNotVector", withChange("[0.5, 0.2, 0]", "7"),
                  "/objects/male/position: expected a vector of 3 numbers"},
        Malformed{"negativeSpeed", withChange("\"speed\": 0.3", "\"speed\": -1"),
                  "/objects/bras1/speed: expected a number >= 0"},
        Malformed{"effectorNotBool", withChange("\"effector\": true", "\"effector\": 1"),
                  "/objects/bras1/effector: expected a truth value"},
        Malformed{"classDefaultMistyped", withChange("\"speed\": 0.2", "\"speed\": \"fast\""),
                  "/classes/arm/attributes/speed: expected a number >= 0"},
        Malformed{"unknownClass", withChange("\"class\": \"connector\"", "\"class\": \"conector\""),
                  "/objects/male/class: unknown class 'conector'"},
        Malformed{"missingClass", withChange("\"class\": \"connector\", ", ""),
                  "/objects/male: missing key \"class\""},
        Malformed{"unknownParent", withChange("\"parent\": \"body\" }", "\"parent\": \"thing\" }"),
                  "/classes/connector/parent: unknown class 'thing'"},
        Malformed{"inheritanceCycle", withChange("\"body\": {}", "\"body\": {\"parent\": \"arm\"}"),
                  "/classes/arm/parent: cycle in class inheritance: arm -> body -> arm"},
        Malformed{"unknownClassKey", withChange("\"room\": {}", "\"room\": {\"attribs\": {}}"),
                  "/classes/room/attribs: unknown key (expected one of parent, attributes)"},
        Malformed{"duplicateObject",
                  withChange("\"male\":  {", "\"bras1\": {\"class\": \"body\"}, \"male\": {"),
                  "/objects/bras1: duplicate key"},
        Malformed{"duplicateNestedKey",
                  withChange("\"speed\": 0.3", "\"speed\": 0.3, \"speed\": 1"),
                  "/objects/bras1/speed: duplicate key"},
        Malformed{"duplicateKeyInArray",
                  withChange("\"kind\": \"slip\"", "\"kind\": \"slip\", \"at\": 1"),
                  "/faults/1/at: duplicate key"},
        Malformed{"containsUnknown", withChange("[\"male\"]", "[\"female\"]"),
                  "/objects/table/contains/0: unknown object 'female'"},
        Malformed{"containedTwice", withChange("[\"male\"]", "[\"male\", \"bras1\"]"),
                  "/objects/table/contains/1: 'bras1' is already contained in 'cell'"},
        Malformed{"containsCycle", withChange("[\"male\"]", "[\"male\", \"cell\"]"),
                  "/objects/table/contains/1: cycle in contains: 'cell' contains 'table'"},
        Malformed{"containsItself", withChange("[\"male\"]", "[\"table\"]"),
                  "/objects/table/contains/0: cycle in contains: 'table' contains 'table'"},
        Malformed{"containsNotName", withChange("[\"male\"]", "[3]"),
                  "/objects/table/contains/0: expected an object name, found a number"},
        Malformed{"factNotTuple", withChange("[\"present\", \"male\"]", "\"present\""),
                  "/facts/1: expected a fact [relation, argument ...], found a string"},
        Malformed{"factRelation", withChange("[\"present\", \"male\"]", "[4, \"male\"]"),
                  "/facts/1/0: expected a relation name, found a number"},
        Malformed{"factArgument", withChange("[\"slot\", \"male\", 3]", "[\"slot\", {}, 3]"),
                  "/facts/2/1: expected a number, a truth value, a string, null or a vector of 3 "
                  "numbers, found an object"},
        Malformed{"duplicateFact", withChange("[\"present\", \"male\"]", "[\"free\", \"bras1\"]"),
                  "/facts/1: duplicate fact (free \"bras1\")"},
        Malformed{"variableName", withChange("\"battery\": 100", "\"bat.tery\": 100"),
                  "/variables/bat.tery: a variable name is not empty and has no '.'"},
        Malformed{"objectName", withChange("\"male\":  {", "\"ma.le\": {"),
                  "/objects/ma.le: an object name is not empty and has no '.'"},
        Malformed{"faultKind", withChange("\"kind\": \"slip\"", "\"kind\": \"drop\""),
                  "/faults/1/kind: expected \"blocked\" or \"slip\""},
        Malformed{"faultEffector",
                  withChange("\"effector\": \"bras1\", \"kind\": \"slip\"",
                             "\"effector\": \"male\", \"kind\": \"slip\""),
                  "/faults/1/effector: 'male' is not an effector"},
        Malformed{"faultTime", withChange("\"at\": 2.0", "\"at\": -1"),
                  "/faults/0/at: expected a time >= 0, found a number"},
        Malformed{"faultBlockedWithoutFor", withChange(", \"for\": 1.5", ""),
                  "/faults/0: missing key \"for\" (how long the effector is blocked)"},
        Malformed{"faultSlipWithFor",
                  withChange("\"kind\": \"slip\"", "\"kind\": \"slip\", \"for\": 1"),
                  "/faults/1/for: a slip is instantaneous: it has no \"for\""},
        Malformed{"faultUnknownKey",
                  withChange("\"kind\": \"slip\"", "\"kind\": \"slip\", \"why\": 1"),
                  "/faults/1/why: unknown key (expected one of at, effector, kind, for)"},
        Malformed{"escapedPath", R"({"objects": {"a/b": {"class": "nope"}}})",
                  "/objects/a~1b/class: unknown class 'nope'"}),
    [](const testing::TestParamInfo<Malformed> &param) { return std::string(param.param.name); });

TEST(WorldFile, syntaxErrorsAreRefusedWithThePlace) {
    Result<kb::WorldFile> file = kb::readWorldFile("{\"objects\": {");
    ASSERT_FALSE(file);
    EXPECT_NE(file.error().find("not JSON"), std::string::npos) << file.error();
    EXPECT_NE(file.error().find("line 1"), std::string::npos) << file.error();
    Result<kb::WorldFile> huge = kb::readWorldFile(R"({"objects": {}, "variables": {"n": 1e999}})");
    ASSERT_FALSE(huge);
    EXPECT_NE(huge.error().find("not JSON"), std::string::npos) << huge.error();
}
