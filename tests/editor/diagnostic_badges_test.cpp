#include "app/studio/main_window.h"
#include "editor/diagnostic_badge_item.h"
#include "editor/diagnostic_badges.h"
#include "editor/diagnostic_node.h"
#include "editor/diagnostics_dock.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "lang/analysis.h"
#include "tests/editor/plan_files.h"

#include <QListWidget>
#include <QTest>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

// act1 is declared; ghost is not: the checker reports it on the act at 0.1.0.0.
const std::string kGhostPlan =
    "(class step (kind atomic) (duration 1 3))\n"
    "(action act1 step)\n"
    "(plan p (params) (seq (act ActAtom act1) (par none (seq (act ActAtom ghost)) (seq "
    "nothing))))\n";

TEST(DiagnosticNodeTest, APlaceBelongsToTheInnermostNodeHoldingIt) {
    const lang::Analysis analysis = lang::analyze(kGhostPlan);
    ASSERT_TRUE(analysis.syntaxOk);
    const int planLine = 3;
    const std::string planText = "(plan p (params) (seq (act ActAtom act1) (par none (seq (act "
                                 "ActAtom ghost)) (seq nothing))))";
    auto columnOf = [&](const std::string &needle) {
        return static_cast<int>(planText.find(needle)) + 1;
    };

    EXPECT_EQ(diagnosticNodeId(analysis.program, {planLine, columnOf("ghost")}), "0.1.0.0");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {planLine, columnOf("act1")}), "0.0");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {planLine, columnOf("none")}), "0.1");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {planLine, columnOf("(params)")}), "0");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {2, 9}), ""); // the instance declaration
    EXPECT_EQ(diagnosticNodeId(analysis.program, {}), "");
}

TEST(DiagnosticNodeTest, APlaceInAClassBodyBelongsToTheBodysNode) {
    const std::string text = "(class pas (kind atomic) (duration 1 2))\n"
                             "(class double (kind composite)\n"
                             "  (body (seq (act ActAtom un) (act ActAtom ghost)))\n"
                             "  (action un pas))\n"
                             "(action d double)\n"
                             "(plan p (seq (act ActComp d)))\n";
    const lang::Analysis analysis = lang::analyze(text);
    ASSERT_TRUE(analysis.syntaxOk);
    const std::string bodyLine = "  (body (seq (act ActAtom un) (act ActAtom ghost)))";
    const int ghost = static_cast<int>(bodyLine.find("ghost")) + 1;
    EXPECT_EQ(diagnosticNodeId(analysis.program, {3, ghost}), "double:0.1");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {3, 10}), "double:0"); // the body's seq
    // The class's other clauses, even after its body, and the declarations after it.
    EXPECT_EQ(diagnosticNodeId(analysis.program, {4, 11}), "");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {5, 9}), "");
    EXPECT_EQ(diagnosticNodeId(analysis.program, {2, 8}), ""); // the class's name
}

TEST(DiagnosticBadgesTest, AnErrorPutsABadgeOnItsNode) {
    test::PlanFiles files;
    PlanDocument document;
    DiagramPane pane(&document);
    DiagnosticBadges badges(&document, pane.scene());
    ASSERT_TRUE(document.load(files.write(QStringLiteral("ghost.yalta"), kGhostPlan)).ok());
    ASSERT_EQ(document.errorCount(), 1);

    ASSERT_EQ(badges.badges().size(), 1u);
    DiagnosticBadgeItem *badge = badges.badge("0.1.0.0");
    ASSERT_NE(badge, nullptr);
    EXPECT_TRUE(badge->isError());
    EXPECT_TRUE(badge->toolTip().contains(QStringLiteral("unknown action 'ghost'")))
        << badge->toolTip().toStdString();
    EXPECT_EQ(badge->scene(), pane.scene());
    // On its node's box, at the top right corner.
    const QRectF box = pane.scene()->nodeItem("0.1.0.0")->box().rect;
    EXPECT_TRUE(box.adjusted(-10, -10, 10, 10).contains(badge->pos()));
    EXPECT_GT(badge->pos().x(), box.center().x());

    // A valid plan has none.
    ASSERT_TRUE(document.load(files.write(QStringLiteral("valid.yalta"), test::kValidPlan)).ok());
    EXPECT_TRUE(badges.badges().empty());
}

TEST(DiagnosticBadgesTest, ClickingADiagnosticSelectsItsNode) {
    test::PlanFiles files;
    studio::MainWindow window;
    ASSERT_TRUE(window.openFile(files.write(QStringLiteral("ghost.yalta"), kGhostPlan)).ok());
    auto *list =
        window.diagnosticsDock()->findChild<QListWidget *>(QStringLiteral("diagnosticsList"));
    ASSERT_NE(list, nullptr);
    ASSERT_EQ(list->count(), 1);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

    const QRect row = list->visualItemRect(list->item(0));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, row.center());

    EXPECT_EQ(window.diagramPane()->scene()->selectedIds(), std::vector<std::string>{"0.1.0.0"});
}

} // namespace
} // namespace yalta::editor
