// The values and facts the operator types (kb/value_text.h), read with the language's
// expression rules over a knowledge base; and the trace line of an operator's edit.

#include "control/trace_writer.h"
#include "kb/knowledge_base.h"
#include "kb/value_text.h"

#include <gtest/gtest.h>
#include <sstream>

namespace yalta {
namespace {

class ValueText : public testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_kb.defineClass("thing", "", {}).ok());
        ASSERT_TRUE(m_kb.createObject("male", "thing", {{"position", expr::Vec3{0.5, 0, 0}}}).ok());
        ASSERT_TRUE(m_kb.setValue("battery", 80.0).ok());
    }
    kb::KnowledgeBase m_kb;
};

TEST_F(ValueText, literalsAndExpressionsAreEvaluatedOverTheKb) {
    EXPECT_EQ(kb::parseValueText("0.25", m_kb).value(), expr::Value(0.25));
    EXPECT_EQ(kb::parseValueText("true", m_kb).value(), expr::Value(true));
    EXPECT_EQ(kb::parseValueText(R"("male")", m_kb).value(), expr::Value(std::string("male")));
    EXPECT_EQ(kb::parseValueText("(vec 0.5 0 0.3)", m_kb).value(),
              expr::Value(expr::Vec3{0.5, 0, 0.3}));
    EXPECT_EQ(kb::parseValueText("(+ *battery 10)", m_kb).value(), expr::Value(90.0));
    EXPECT_EQ(kb::parseValueText("*male.position", m_kb).value(),
              expr::Value(expr::Vec3{0.5, 0, 0}));
}

TEST_F(ValueText, aBadValueIsRefusedWithItsColumn) {
    for (const char *bad : {"", "(vec 0.5 0", "0.3 0.4", "(+ 1 \"a\")", "bras1", ")"}) {
        Result<expr::Value> v = kb::parseValueText(bad, m_kb);
        EXPECT_FALSE(v.ok()) << bad;
    }
    const Result<expr::Value> extra = kb::parseValueText("0.3 0.4", m_kb);
    ASSERT_FALSE(extra.ok());
    EXPECT_EQ(extra.error().rfind("column 5: ", 0), 0u) << extra.error();
    const Result<expr::Value> name = kb::parseValueText("bras1", m_kb);
    ASSERT_FALSE(name.ok());
    EXPECT_NE(name.error().find(R"("bras1")"), std::string::npos) << name.error();
}

TEST_F(ValueText, aFactIsARelationWithEvaluatedArguments) {
    Result<kb::Fact> fact = kb::parseFactText(R"((holds "bras1" "male"))", m_kb);
    ASSERT_TRUE(fact.ok()) << fact.error();
    EXPECT_EQ(fact.value(), (kb::Fact{"holds", {std::string("bras1"), std::string("male")}}));
    EXPECT_EQ(kb::parseFactText("(level (* 2 3))", m_kb).value(), (kb::Fact{"level", {6.0}}));
    EXPECT_FALSE(kb::parseFactText(R"("male")", m_kb).ok());
    EXPECT_FALSE(kb::parseFactText("(holds bras1)", m_kb).ok());
}

TEST(OperatorEditTrace, isAnOperatorLineWithTheEdit) {
    std::ostringstream out;
    control::TraceWriter trace(out);
    trace.operatorEdit(1.5, R"(add (free "bras1"))");
    trace.flush();
    EXPECT_EQ(out.str(),
              "{\"kind\":\"operator\",\"time\":1.5,\"edit\":\"add (free \\\"bras1\\\")\"}\n");
}

} // namespace
} // namespace yalta
