#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/plan_document.h"
#include "editor/sync_rule_tool.h"

#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

class SyncRuleToolTest : public ::testing::Test {
protected:
    void open(const QString &example) {
        ASSERT_TRUE(m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/") + example).ok());
        m_scene.showPlan(m_document.program());
        QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                         [this] { m_scene.showPlan(m_document.program()); });
    }
    bool has(const std::string &text) const {
        return m_document.text().find(text) != std::string::npos;
    }

    PlanDocument m_document;
    diagram::DiagramScene m_scene;
    diagram::DiagramView m_view{&m_scene};
    SyncRuleTool m_tool{&m_document, &m_scene, &m_view};
};

TEST_F(SyncRuleToolTest, AddsARuleToTheParsGraph) {
    open(QStringLiteral("synchronisation.yalta"));
    const std::string original = m_document.text();
    ASSERT_TRUE(m_tool.addRule("0.0.1.0", "0.0.2.1", lang::SyncKind::Before)); // act3, act6
    EXPECT_TRUE(has("(before act4 act6) (before act3 act6))"));
    EXPECT_EQ(m_scene.syncItems().size(), 4u);
    EXPECT_EQ(m_document.undoStack()->count(), 1);
    m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);
}

TEST_F(SyncRuleToolTest, AParWithoutGraphGetsANewOne) {
    open(QStringLiteral("every_construct.yalta"));
    // b2_suivi and mesure, in the nested par none.
    ASSERT_TRUE(m_tool.addRule("0.1.0.0.1.1.0.0", "0.1.0.0.1.1.1.0", lang::SyncKind::With));
    EXPECT_EQ(m_document.findNode("0.1.0.0.1.1")->name.text, "G1");
    EXPECT_TRUE(has("(sync G1 (with b2_suivi mesure))"));
    EXPECT_EQ(m_document.undoStack()->count(), 1); // naming the par and the rule: one step
}

TEST_F(SyncRuleToolTest, ActionsOfNoCommonGraphGetNoRule) {
    open(QStringLiteral("every_construct.yalta"));
    const std::string original = m_document.text();
    // b1_approche is in G_cycle's graph; b2_suivi in the nested par's own.
    EXPECT_FALSE(m_tool.addRule("0.1.0.0.0.0", "0.1.0.0.1.1.0.0", lang::SyncKind::Before));
    EXPECT_FALSE(m_tool.addRule("0.1.0.0.0.0", "0.1.0.0.0.0", lang::SyncKind::Before));
    EXPECT_FALSE(m_tool.addRule("0.1.0.0", "0.1.0.1", lang::SyncKind::Before)); // not acts
    EXPECT_EQ(m_document.text(), original);
}

TEST_F(SyncRuleToolTest, ShiftDragFromOneActionToAnotherDrawsABeforeRule) {
    open(QStringLiteral("synchronisation.yalta"));
    m_view.resize(900, 400);
    m_view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_view));
    m_view.setZoom(1.0);
    m_view.centerOn(m_scene.sceneRect().center());
    auto centre = [this](const std::string &id) {
        return m_view.mapFromScene(m_scene.nodeItem(id)->box().rect.center());
    };
    QWidget *viewport = m_view.viewport();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ShiftModifier, centre("0.0.0.0")); // act1
    QTest::mouseMove(viewport, centre("0.0.1.0"));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ShiftModifier, centre("0.0.1.0")); // act3

    EXPECT_TRUE(has("(before act1 act3))"));
    EXPECT_TRUE(m_scene.selectedIds().empty()); // the drag selected nothing
    EXPECT_EQ(m_scene.items().size(), m_scene.nodeItems().size() + m_scene.syncItems().size());
}

} // namespace
} // namespace yalta::editor
