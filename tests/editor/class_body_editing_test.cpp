// Composite class bodies drawn in their own tabs of the studio with the same tools as the
// main plan: palette drops on insertion points, the properties dock, the clipboard, the
// keyboard and sync rules drawn with the mouse (gui.md §2). A newcomer draws every term of
// the report's §4.1 plan this way and gets the file's canonical text.

#include "app/studio/main_window.h"
#include "editor/class_body_view.h"
#include "editor/diagnostic_badge_item.h"
#include "editor/diagnostic_badges.h"
#include "editor/diagnostic_node.h"
#include "editor/diagnostics_dock.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/diagram_tabs.h"
#include "editor/diagram_view_actions.h"
#include "editor/edit_actions.h"
#include "editor/node_search_box.h"
#include "editor/palette_dock.h"
#include "editor/plan_document.h"
#include "editor/properties_dock.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/palette_drop.h"
#include "tests/editor/plan_files.h"
#include "tests/editor/studio_fixture.h"

#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <gtest/gtest.h>
#include <utility>
#include <vector>

namespace yalta::editor {
namespace {

using Kind = commands::InsertionTarget::Kind;
using test::Actuals;

// text with the part from `from` up to (not including) `to` removed; both must be there.
std::string cut(std::string text, const std::string &from, const std::string &to) {
    const std::size_t start = text.find(from);
    const std::size_t end = text.find(to, start);
    EXPECT_NE(start, std::string::npos) << from;
    EXPECT_NE(end, std::string::npos) << to;
    if (start != std::string::npos && end != std::string::npos)
        text.erase(start, end - start);
    return text;
}

using ClassBodyEditingTest = test::StudioFixture;

TEST_F(ClassBodyEditingTest, ANewcomerDrawsEveryTermOfTheConnectorAssemblyWithTheMouse) {
    const std::string file =
        test::readPlanText(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    // The declarations of the file without the composites' local actions and bodies, and
    // a plan whose body is empty: every term is drawn from nothing.
    std::string start = cut(file, "  (action aller_objet", "  (body");
    start = cut(start, "(body (seq (act ActAtom aller_objet)", "\n\n; Aligner");
    start.insert(start.find("\n\n; Aligner"), "(body (seq nothing)))");
    start = cut(start, "  (action aligner_objets", "  (body");
    start = cut(start, "(body\n    (seq (act ActAtom aligner_objets)", "\n\n; The plan's actions");
    start.insert(start.find("\n\n; The plan's actions"), "(body (seq nothing)))");
    start.erase(start.find("  (seq\n    (par none"));
    start += "  (seq nothing))\n";
    open(start);
    ASSERT_EQ(document().errorCount(), 0) << document().text();
    const std::string original = document().text();

    // chercher: go to the object, take it, come back.
    ClassBodyView *chercher = openBody(QStringLiteral("chercher"));
    ASSERT_NE(chercher, nullptr);
    EXPECT_EQ(tabs().currentScene(), chercher->scene());
    drop(QStringLiteral("aller"), {Kind::Body, "chercher:0", 0});
    // The class's own instance, declared in its scope, and selected in its tab.
    const lang::ClassDecl *cls = document().program().findClass("chercher");
    ASSERT_EQ(cls->actions.size(), 1u);
    EXPECT_EQ(cls->actions.front().name.text, "aller_1");
    EXPECT_EQ(document().program().findAction("aller_1"), nullptr);
    EXPECT_EQ(chercher->scene()->selectedIds(), std::vector<std::string>{"chercher:0.0"});
    EXPECT_EQ(m_window.propertiesDock()->nodeId(), "chercher:0.0");
    // Renamed in the properties: the declaration and the act follow.
    type(QStringLiteral("instanceEdit"), QStringLiteral("aller_objet"));
    EXPECT_EQ(document().program().findClass("chercher")->actions.front().name.text, "aller_objet");
    for (const auto &[param, value] :
         Actuals{{"effecteur", "effecteur"}, {"ou", "ou"}, {"mode", "\"auto\""}})
        type(QStringLiteral("param_") + param, value);
    placeAction(QStringLiteral("prendre"), {Kind::Instruction, "chercher:0", 1},
                QStringLiteral("prendre_objet"),
                {{"effecteur", "effecteur"}, {"quoi", "objet"}, {"mode", "\"auto\""}});
    placeAction(QStringLiteral("aller"), {Kind::Instruction, "chercher:0", 2},
                QStringLiteral("aller_retour"),
                {{"effecteur", "effecteur"}, {"ou", "retour"}, {"mode", "\"auto\""}});
    EXPECT_EQ(document().errorCount(), 0) << document().text();

    // The keyboard and the clipboard act on the body too.
    const std::string drawn = document().text();
    chercher->scene()->selectIds({"chercher:0.2"});
    QTest::keyClick(chercher->view(), Qt::Key_Up, Qt::AltModifier);
    EXPECT_EQ(chercher->scene()->selectedIds(), std::vector<std::string>{"chercher:0.1"});
    EXPECT_EQ(document().findNode("chercher:0.1")->name.text, "aller_retour");
    QTest::keyClick(chercher->view(), Qt::Key_Down, Qt::AltModifier);
    EXPECT_EQ(document().text(), drawn);
    chercher->scene()->selectIds({"chercher:0.2"});
    QTest::keyClick(chercher->view(), Qt::Key_X, Qt::ControlModifier);
    EXPECT_EQ(document().findNode("chercher:0.2"), nullptr);
    chercher->scene()->selectIds({"chercher:0.1"});
    QTest::keyClick(chercher->view(), Qt::Key_V, Qt::ControlModifier);
    EXPECT_EQ(document().text(), drawn);

    drawAssemblerBody();

    // The plan: the palette offers the plan's own unused instances there, not the bodies'.
    tabs().setCurrentIndex(0);
    EXPECT_EQ(palette().list()->findItems(QStringLiteral("chercher_male"), Qt::MatchExactly).size(),
              1);
    EXPECT_TRUE(
        palette().list()->findItems(QStringLiteral("aller_objet"), Qt::MatchExactly).isEmpty());
    drop(QStringLiteral("assemblage"), {Kind::Body, "0", 0});
    drop(QStringLiteral("par"), {Kind::Instruction, "0", 1});
    QTest::keyClick(tabs().currentView(), Qt::Key_Up, Qt::AltModifier);
    drop(QStringLiteral("chercher_male"), {Kind::Body, "0.0.0", 0});
    drop(QStringLiteral("chercher_femelle"), {Kind::Body, "0.0.1", 0});

    EXPECT_EQ(document().errorCount(), 0);
    EXPECT_EQ(document().warningCount(), 0);
    ASSERT_TRUE(document().save(m_files.path("connecteurs.yalta")).ok());
    const std::string expected = lang::print(lang::analyze(file).program);
    EXPECT_EQ(test::readPlanText(m_files.path("connecteurs.yalta")), expected);
    PlanDocument reopened;
    ASSERT_TRUE(reopened.load(m_files.path("connecteurs.yalta")).ok());
    EXPECT_EQ(reopened.text(), expected);

    // Every step was one undoable edit: undone, the declarations alone are left.
    while (document().undoStack()->canUndo())
        document().undoStack()->undo();
    EXPECT_EQ(document().text(), original);
}

TEST_F(ClassBodyEditingTest, ASyncRuleDrawnInABodyGoesToTheClassesOwnGraph) {
    open("(yalta 1)\n"
         "(class pas (kind atomic) (duration 1 2))\n"
         "(class double (kind composite) (body (seq nothing)))\n"
         "(action d double)\n"
         "(plan p (seq (act ActComp d)))\n");
    ClassBodyView *body = openBody(QStringLiteral("double"));
    ASSERT_NE(body, nullptr);
    drop(QStringLiteral("par"), {Kind::Body, "double:0", 0});
    drop(QStringLiteral("pas"), {Kind::Body, "double:0.0.0", 0});
    drop(QStringLiteral("pas"), {Kind::Body, "double:0.0.1", 0});
    const std::string before = document().text();

    // Shift+drag from the first branch's action to the second's.
    const auto centre = [body](const std::string &id) {
        const diagram::NodeItem *item = body->scene()->nodeItem(id);
        EXPECT_NE(item, nullptr) << id;
        return item ? body->view()->mapFromScene(item->box().rect.center()) : QPoint();
    };
    body->view()->fitToWindow();
    QWidget *viewport = body->view()->viewport();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ShiftModifier, centre("double:0.0.0.0"));
    QTest::mouseMove(viewport, centre("double:0.0.1.0"));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ShiftModifier, centre("double:0.0.1.0"));

    const lang::ClassDecl *cls = document().program().findClass("double");
    ASSERT_EQ(cls->syncs.size(), 1u);
    EXPECT_EQ(cls->syncs.front().name.text, "G1");
    ASSERT_EQ(cls->syncs.front().rules.size(), 1u);
    EXPECT_EQ(cls->syncs.front().rules.front().first.text, "pas_1");
    EXPECT_EQ(cls->syncs.front().rules.front().second.text, "pas_2");
    EXPECT_TRUE(document().program().syncs.empty());
    EXPECT_EQ(document().errorCount(), 0) << document().text();
    EXPECT_EQ(body->scene()->syncItems().size(), 1u);

    // The par's properties show the class's graph, and remove its rule.
    body->scene()->selectIds({"double:0.0"});
    QComboBox *sync = field<QComboBox>(QStringLiteral("syncCombo"));
    ASSERT_NE(sync, nullptr);
    EXPECT_EQ(sync->currentText(), QStringLiteral("G1"));
    QPushButton *remove = field<QPushButton>(QStringLiteral("removeRule_0"));
    ASSERT_NE(remove, nullptr);
    remove->click();
    EXPECT_TRUE(document().program().findClass("double")->syncs.front().rules.empty());
    document().undoStack()->undo();
    document().undoStack()->undo();
    EXPECT_EQ(document().text(), before);
}

TEST_F(ClassBodyEditingTest, ADiagnosticInABodyIsShownOnItsNodeInTheBodysTab) {
    open("(yalta 1)\n"
         "(class pas (kind atomic) (duration 1 2))\n"
         "(class double (kind composite)\n"
         "  (action un pas)\n"
         "  (body (seq (act ActAtom un) (act ActAtom ghost))))\n"
         "(action d double)\n"
         "(plan p (seq (act ActComp d)))\n");
    ASSERT_EQ(document().errorCount(), 1) << document().text();
    const lang::Diagnostic &ghost = document().diagnostics().front();
    EXPECT_EQ(diagnosticNodeId(document().program(), ghost.pos), "double:0.1");
    // Activated in the diagnostics dock: the body's tab opens on the node, with its badge.
    emit m_window.diagnosticsDock()->diagnosticActivated(ghost.pos.line, ghost.pos.column);
    ClassBodyView *body = tabs().classTab(QStringLiteral("double"));
    ASSERT_NE(body, nullptr);
    EXPECT_EQ(tabs().currentWidget(), body);
    EXPECT_EQ(body->scene()->selectedIds(), std::vector<std::string>{"double:0.1"});
    DiagnosticBadgeItem *badge = body->diagnosticBadges()->badge("double:0.1");
    ASSERT_NE(badge, nullptr);
    EXPECT_TRUE(badge->isError());
    EXPECT_EQ(badge->scene(), body->scene());
    // The plan's diagram has no badge for it.
    EXPECT_TRUE(m_window.diagnosticBadges()->badges().empty());
    // Fixed in the body (the act deleted), the badge goes.
    body->scene()->selectIds({"double:0.1"});
    m_window.editActions()->deleteAction()->trigger();
    EXPECT_EQ(document().errorCount(), 0);
    EXPECT_TRUE(body->diagnosticBadges()->badges().empty());
}

TEST_F(ClassBodyEditingTest, ClosingABodysTabGivesThePanelsBackToThePlan) {
    open(test::readPlanText(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta")));
    ClassBodyView *body = openBody(QStringLiteral("chercher"));
    ASSERT_NE(body, nullptr);
    // The tab's search box finds the body's nodes, by class or parameter value too.
    auto *search = body->findChild<NodeSearchBox *>();
    ASSERT_NE(search, nullptr);
    QTest::keyClicks(search, QStringLiteral("prendre"));
    QTest::keyClick(search, Qt::Key_Return);
    EXPECT_EQ(body->scene()->selectedIds(), std::vector<std::string>{"chercher:0.1"});
    EXPECT_EQ(search->search(QStringLiteral("objet")), 2); // aller_objet, (quoi objet)
    EXPECT_EQ(body->scene()->selectedIds(),
              (std::vector<std::string>{"chercher:0.0", "chercher:0.1"}));
    body->scene()->selectIds({"chercher:0.1"});
    EXPECT_EQ(m_window.propertiesDock()->nodeId(), "chercher:0.1");
    // The View menu fits and zooms the body now, not the plan.
    const auto inAMenu = [](QAction *action) {
        const QList<QObject *> holders = action->associatedObjects();
        return std::any_of(holders.begin(), holders.end(),
                           [](QObject *holder) { return qobject_cast<QMenu *>(holder); });
    };
    EXPECT_TRUE(inAMenu(body->viewActions()->fitAction()));
    EXPECT_TRUE(inAMenu(body->viewActions()->exportAction()));
    DiagramViewActions *planActions = m_window.diagramPane()->viewActions();
    EXPECT_FALSE(inAMenu(planActions->fitAction()));
    emit tabs().tabCloseRequested(tabs().indexOf(body));
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    EXPECT_TRUE(inAMenu(planActions->fitAction()));
    EXPECT_TRUE(inAMenu(planActions->zoomOutAction()));
    EXPECT_EQ(tabs().currentScene(), m_window.diagramPane()->scene());
    EXPECT_EQ(palette().scene(), m_window.diagramPane()->scene());
    // Inserting now goes to the plan.
    ASSERT_TRUE(palette().insert(QStringLiteral("nothing")));
    EXPECT_EQ(document().program().plan->body.children.size(), 3u);
    EXPECT_EQ(m_window.propertiesDock()->nodeId(), "0.2");
}

} // namespace
} // namespace yalta::editor
