// KbEdits on its own (issue 15: the operator's KB edits out of RunSession): each edit is
// applied at once and logged; a bad one is refused with its reason and changes nothing.

#include "monitor/kb_edits.h"
#include "tests/monitor/controller_rig.h"
#include "tests/monitor/run_fixture.h"

#include <QSignalSpy>

namespace yalta::monitor::test {
namespace {

class KbEditsTest : public testing::Test {
protected:
    ControllerRig m_rig{kFetch, armWorld()};
    KbEdits m_edits{*m_rig.controller, m_rig.file.kb, *m_rig.program};
    kb::KnowledgeBase &kb() { return m_rig.file.kb; }
};

TEST_F(KbEditsTest, aValueKeepsItsPathsType) {
    const Status wrong = m_edits.setValueText("male.position", "3");
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.error().find("holds a vector, not a number"), std::string::npos)
        << wrong.error();
    EXPECT_TRUE(m_rig.observer.edits.empty());
    QSignalSpy state(&m_edits, &KbEdits::stateChanged);
    ASSERT_TRUE(m_edits.setValueText("male.position", "(vec 0.2 0 0)").ok());
    EXPECT_EQ(kb().read("male.position"), expr::Value(expr::Vec3{0.2, 0, 0}));
    EXPECT_EQ(m_rig.observer.edits.size(), 1u);
    EXPECT_EQ(state.count(), 1);
}

TEST_F(KbEditsTest, aFactMustBeOfARelationThePlanDeclares) {
    EXPECT_FALSE(m_edits.addFactText(R"((nosuch "x"))").ok());
    EXPECT_FALSE(m_edits.addFactText(R"((free "bras1" "male"))").ok()); // free takes one
    EXPECT_FALSE(m_edits.addFactText(R"((free "bras1"))").ok());        // it holds already
    ASSERT_TRUE(m_edits.removeFactText(R"((free "bras1"))").ok());
    EXPECT_FALSE(m_edits.removeFactText(R"((free "bras1"))").ok());
    ASSERT_TRUE(m_edits.addFactText(R"((free "bras1"))").ok());
    EXPECT_EQ(m_rig.observer.edits,
              (std::vector<std::string>{R"(del (free "bras1"))", R"(add (free "bras1"))"}));
}

TEST_F(KbEditsTest, aStockGetsTheFirstFreeNamesInItsContainer) {
    ASSERT_TRUE(m_edits.defineClass("peg", "thing").ok());
    ASSERT_TRUE(m_edits.createInstance("tray", "thing", "").ok());
    EXPECT_FALSE(m_edits.createInstance("lost", "thing", "nowhere").ok());
    EXPECT_FALSE(kb().findObject("lost"));
    Result<std::vector<std::string>> first = m_edits.addStock("tray", "peg", 2);
    ASSERT_TRUE(first.ok()) << first.error();
    EXPECT_EQ(first.value(), (std::vector<std::string>{"peg_1", "peg_2"}));
    Result<std::vector<std::string>> more = m_edits.addStock("tray", "peg", 1);
    ASSERT_TRUE(more.ok());
    EXPECT_EQ(more.value(), std::vector<std::string>{"peg_3"});
    EXPECT_FALSE(m_edits.addStock("tray", "peg", 0).ok());
    EXPECT_FALSE(m_edits.addStock("tray", "nosuch", 1).ok());
    EXPECT_EQ(m_rig.observer.edits.size(), 4u); // class, instance, two stocks
}

} // namespace
} // namespace yalta::monitor::test
