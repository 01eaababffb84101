#include "editor/commands/insert_nodes_command.h"
#include "editor/diagram/diagram_export.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/minimap_widget.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram/sync_item.h"
#include "editor/diagram_pane.h"
#include "editor/node_search.h"
#include "editor/plan_document.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/plan_files.h"

#include <QApplication>
#include <QImage>
#include <QLineEdit>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>
#include <functional>
#include <gtest/gtest.h>

namespace yalta::editor::diagram {
namespace {

using test::examplePlans;
using test::loadExample;

void forEachNode(const lang::Node &node, const std::function<void(const lang::Node &)> &visit) {
    visit(node);
    for (const lang::Node &child : node.children)
        forEachNode(child, visit);
}

// The sync rules the plan's pars name, counted from the declarations.
std::size_t ruleCount(const lang::Program &program) {
    std::size_t rules = 0;
    forEachNode(program.plan->body, [&](const lang::Node &node) {
        if (node.kind == lang::NodeKind::Par)
            if (const lang::SyncDecl *sync = program.findSync(node.name.text))
                rules += sync->rules.size();
    });
    return rules;
}

bool isAncestor(const std::string &ancestor, const std::string &id) {
    return id.size() > ancestor.size() && id.compare(0, ancestor.size(), ancestor) == 0
           && id[ancestor.size()] == '.';
}

TEST(DiagramSceneTest, EveryExamplePlanHasOneItemPerNodeAndPerSyncRule) {
    for (const QString &path : examplePlans()) {
        SCOPED_TRACE(path.toStdString());
        const lang::Program program = loadExample(path);
        DiagramScene scene;
        scene.showPlan(program);

        std::size_t nodes = 0;
        forEachNode(program.plan->body, [&](const lang::Node &node) {
            ++nodes;
            const NodeItem *item = scene.nodeItem(node.id);
            ASSERT_NE(item, nullptr) << node.id;
            EXPECT_EQ(item->nodeId(), node.id);
        });
        EXPECT_EQ(scene.nodeItems().size(), nodes);
        EXPECT_EQ(scene.syncItems().size(), ruleCount(program));
        EXPECT_EQ(static_cast<std::size_t>(scene.items().size()), nodes + ruleCount(program));
        EXPECT_TRUE(scene.sceneRect().contains(scene.itemsBoundingRect()));
    }
}

TEST(DiagramSceneTest, NoTwoNodeItemsOverlapUnlessOneContainsTheOther) {
    for (const QString &path : examplePlans()) {
        SCOPED_TRACE(path.toStdString());
        DiagramScene scene;
        scene.showPlan(loadExample(path));
        const std::vector<NodeItem *> &items = scene.nodeItems();
        for (std::size_t i = 0; i < items.size(); ++i)
            for (std::size_t j = i + 1; j < items.size(); ++j) {
                const std::string &a = items[i]->nodeId(), &b = items[j]->nodeId();
                if (isAncestor(a, b) || isAncestor(b, a))
                    continue;
                EXPECT_FALSE(items[i]->box().rect.intersects(items[j]->box().rect))
                    << a << " and " << b;
            }
    }
}

TEST(DiagramSceneTest, SecondOpenGivesTheSameLayout) {
    for (const QString &path : examplePlans()) {
        SCOPED_TRACE(path.toStdString());
        PlanDocument first, second;
        ASSERT_TRUE(first.load(path).ok());
        ASSERT_TRUE(second.load(path).ok());
        DiagramPane firstPane(&first), secondPane(&second);
        EXPECT_TRUE(firstPane.scene()->diagramLayout() == secondPane.scene()->diagramLayout());
        EXPECT_EQ(firstPane.scene()->sceneRect(), secondPane.scene()->sceneRect());
        // And the same again after reloading into the same pane.
        const DiagramLayout before = firstPane.scene()->diagramLayout();
        ASSERT_TRUE(first.load(path).ok());
        EXPECT_TRUE(firstPane.scene()->diagramLayout() == before);
    }
}

TEST(DiagramSceneTest, EveryIconNamedByTheExamplesLoads) {
    for (const QString &path : examplePlans()) {
        DiagramScene scene;
        scene.showPlan(loadExample(path));
        for (const NodeItem *item : scene.nodeItems()) {
            if (item->box().icon.empty())
                continue;
            EXPECT_FALSE(scene.style().icon(item->box().icon, 24).isNull()) << item->box().icon;
        }
    }
    DiagramScene scene;
    EXPECT_TRUE(scene.style().icon("no_such_icon", 24).isNull());
}

TEST(DiagramSceneTest, StatusesAreSetByIdAndSurviveARelayout) {
    const lang::Program program =
        loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta"));
    DiagramScene scene;
    scene.showPlan(program);

    EXPECT_TRUE(scene.setStatus("0.0.0.0", exec::NodeStatus::Running));
    EXPECT_FALSE(scene.setStatus("9.9", exec::NodeStatus::Done));
    EXPECT_EQ(scene.nodeItem("0.0.0.0")->status(), exec::NodeStatus::Running);
    EXPECT_FALSE(scene.nodeItem("0.0.0.1")->status().has_value());
    scene.nodeItem("0.0.1.0")->setSelected(true);

    scene.showPlan(program); // the editor relays out after each edit
    EXPECT_EQ(scene.nodeItem("0.0.0.0")->status(), exec::NodeStatus::Running);
    EXPECT_EQ(scene.selectedIds(), std::vector<std::string>{"0.0.1.0"});

    scene.clearStatuses();
    EXPECT_FALSE(scene.nodeItem("0.0.0.0")->status().has_value());
}

TEST(DiagramSceneTest, SyncItemsAreDrawnAboveNodes) {
    DiagramScene scene;
    scene.showPlan(loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")));
    ASSERT_EQ(scene.syncItems().size(), 3u);
    for (const SyncItem *sync : scene.syncItems())
        for (const NodeItem *node : scene.nodeItems())
            EXPECT_GT(sync->zValue(), node->zValue());
    // Deeper nodes are drawn above the constructs that hold them.
    EXPECT_GT(scene.nodeItem("0.0.0.0")->zValue(), scene.nodeItem("0.0")->zValue());
}

TEST(DiagramSceneTest, TooltipsNameTheNodeAndTheRule) {
    DiagramScene scene;
    scene.showPlan(loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")));
    EXPECT_EQ(scene.nodeItem("0.0.0.0")->toolTipText(), QStringLiteral("act1 : step  (0.0.0.0)"));
    const SyncItem *before = scene.syncItems()[1]; // (before act1 act5), arching over act3
    EXPECT_EQ(before->toolTipText(), QStringLiteral("G1: (before 0.0.0.0 0.0.2.0)"));
    // Only the line is the rule's shape, not the boxes it passes over.
    EXPECT_FALSE(before->shape().contains(scene.nodeItem("0.0.1.0")->box().rect.center()));
    EXPECT_TRUE(before->shape().contains(before->link().from));
}

TEST(DiagramSceneTest, ExportsSvgAndPng) {
    DiagramScene scene;
    scene.showPlan(loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")));
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());

    const QString svgPath = dir.filePath(QStringLiteral("plan.svg"));
    ASSERT_TRUE(exportSvg(scene, svgPath).ok());
    QFile svg(svgPath);
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    const QByteArray svgText = svg.readAll();
    EXPECT_TRUE(svgText.contains("<svg"));
    EXPECT_TRUE(svgText.contains("b1_approche")); // the text is in the drawing

    const QString pngPath = dir.filePath(QStringLiteral("plan.png"));
    ASSERT_TRUE(exportPng(scene, pngPath).ok());
    const QImage png(pngPath);
    ASSERT_FALSE(png.isNull());
    EXPECT_EQ(png.width(), qCeil(scene.sceneRect().width()));
    EXPECT_EQ(png.height(), qCeil(scene.sceneRect().height()));
    // Not blank: the boxes' borders are dark.
    int dark = 0;
    for (int y = 0; y < png.height(); y += 2)
        for (int x = 0; x < png.width(); x += 2)
            dark += qGray(png.pixel(x, y)) < 100;
    EXPECT_GT(dark, 100);

    EXPECT_FALSE(exportPng(scene, dir.filePath(QStringLiteral("missing/plan.png"))).ok());
}

TEST(DiagramSceneTest, CtrlWheelZoomsAndFitShowsTheWholePlan) {
    DiagramScene scene;
    scene.showPlan(loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")));
    DiagramView view(&scene);
    view.resize(400, 300);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));

    view.fitToWindow();
    // The scroll bars the first zoom needed go away in the next layout pass; the view
    // fits again then.
    QApplication::processEvents();
    const QRect shown = view.mapFromScene(scene.sceneRect()).boundingRect();
    EXPECT_TRUE(view.viewport()->rect().adjusted(-2, -2, 2, 2).contains(shown));
    const double fitted = view.zoom();
    EXPECT_LT(fitted, 1.0);

    const QPointF centre = view.viewport()->rect().center();
    QWheelEvent up(centre, view.viewport()->mapToGlobal(centre), QPoint(), QPoint(0, 120),
                   Qt::NoButton, Qt::ControlModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view.viewport(), &up);
    EXPECT_NEAR(view.zoom(), fitted * 1.15, 1e-9);
    EXPECT_FALSE(view.fitsToWindow()); // the user zoomed: resizing no longer refits

    QWheelEvent plain(centre, view.viewport()->mapToGlobal(centre), QPoint(), QPoint(0, -120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view.viewport(), &plain);
    EXPECT_NEAR(view.zoom(), fitted * 1.15, 1e-9); // a plain wheel scrolls

    view.setZoom(100);
    EXPECT_EQ(view.zoom(), DiagramView::kMaxZoom);
}

TEST(DiagramSceneTest, PaneFollowsTheDocument) {
    test::PlanFiles files;
    PlanDocument document;
    DiagramPane pane(&document);
    EXPECT_TRUE(pane.scene()->nodeItems().empty());

    ASSERT_TRUE(document.load(files.write(QStringLiteral("valid.yalta"), test::kValidPlan)).ok());
    EXPECT_EQ(pane.scene()->nodeItems().size(), 2u); // the seq and its action
    ASSERT_NE(pane.scene()->nodeItem("0.0"), nullptr);
    EXPECT_EQ(pane.scene()->nodeItem("0.0")->box().title, "act1");

    // A text that does not parse leaves the last good diagram.
    ASSERT_TRUE(
        document.load(files.write(QStringLiteral("broken.yalta"), "(plan p (params) (seq")).ok());
    EXPECT_FALSE(document.syntaxOk());
    EXPECT_EQ(pane.scene()->nodeItems().size(), 2u);
}

TEST(DiagramSceneTest, SearchFindsNodesByNameClassAndParameter) {
    PlanDocument document;
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")).ok());
    DiagramPane pane(&document);

    // By instance name, case-insensitively.
    EXPECT_EQ(findNodes(document.program(), "B1_"),
              (std::vector<std::string>{"0.1.0.0.0.0", "0.1.0.0.0.1", "0.1.0.0.0.2"}));
    // By class: suivre is b2_suivi's class, and no other's.
    EXPECT_EQ(findNodes(document.program(), "suivre"), std::vector<std::string>{"0.1.0.0.1.1.0.0"});
    // By a parameter's text: (ou *bras2.home) is b2_recul's.
    EXPECT_EQ(findNodes(document.program(), "*bras2.home"),
              std::vector<std::string>{"0.1.0.0.1.2"});
    // An event.
    EXPECT_EQ(findNodes(document.program(), "porte"), std::vector<std::string>{"0.0"});
    EXPECT_TRUE(findNodes(document.program(), "").empty());

    QTest::keyClicks(pane.searchEdit(), QStringLiteral("mesure"));
    QTest::keyClick(pane.searchEdit(), Qt::Key_Return);
    // The action mesure (class mesurer): found by its name and its class, once.
    EXPECT_EQ(pane.scene()->selectedIds(), std::vector<std::string>{"0.1.0.0.1.1.1.0"});
    EXPECT_EQ(pane.search(QStringLiteral("no such thing")), 0);
    EXPECT_TRUE(pane.scene()->selectedIds().empty());
}

// issue 18: on a large plan at fit-all, the node Find selects was a dot.
TEST(DiagramSceneTest, FindComesCloseEnoughToReadTheNode) {
    PlanDocument document;
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")).ok());
    DiagramPane pane(&document);
    pane.resize(800, 600);
    pane.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&pane));
    pane.view()->setZoom(0.05);

    ASSERT_EQ(pane.search(QStringLiteral("mesure")), 1);

    EXPECT_GE(pane.view()->zoom(), 1.0);
    const NodeItem *found = pane.scene()->nodeItem("0.1.0.0.1.1.1.0");
    ASSERT_NE(found, nullptr);
    const QRect shown = pane.view()->mapFromScene(found->box().rect).boundingRect();
    EXPECT_TRUE(pane.view()->viewport()->rect().contains(shown.center()));
}

// issue 18: the middle button pans over a box as over the background.
TEST(DiagramSceneTest, MiddleButtonPansOverABox) {
    PlanDocument document;
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")).ok());
    DiagramPane pane(&document);
    pane.resize(800, 600);
    pane.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&pane));
    DiagramView &view = *pane.view();
    view.setZoom(1.5);
    const NodeItem *box = pane.scene()->nodeItem("0.1.0.0.0.0");
    ASSERT_NE(box, nullptr);
    view.centerOn(box->box().rect.center());
    const QPoint on = view.mapFromScene(box->box().rect.center());
    const QPointF before = view.mapToScene(view.viewport()->rect().center());

    QTest::mousePress(view.viewport(), Qt::MiddleButton, {}, on);
    QMouseEvent move(QEvent::MouseMove, on + QPoint(-80, -60),
                     view.viewport()->mapToGlobal(on + QPoint(-80, -60)), Qt::NoButton,
                     Qt::MiddleButton, Qt::NoModifier);
    QApplication::sendEvent(view.viewport(), &move);
    QTest::mouseRelease(view.viewport(), Qt::MiddleButton, {}, on + QPoint(-80, -60));

    const QPointF after = view.mapToScene(view.viewport()->rect().center());
    EXPECT_GT(after.x() - before.x(), 20.0);
    EXPECT_GT(after.y() - before.y(), 20.0);
    EXPECT_TRUE(pane.scene()->selectedIds().empty()); // the box was not selected
}

// issue 18: a small plan, its window grown from small to large, showed a minimap.
TEST(DiagramSceneTest, MinimapStaysHiddenForAPlanThatFitsAfterTheWindowGrows) {
    PlanDocument document;
    test::PlanFiles files;
    ASSERT_TRUE(document.load(files.write(QStringLiteral("p.yalta"), test::kValidPlan)).ok());
    DiagramPane pane(&document);
    pane.resize(120, 90);
    pane.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&pane));
    pane.view()->setZoom(1.0);
    pane.resize(800, 600);
    QApplication::processEvents();

    EXPECT_FALSE(pane.minimap()->isVisible());
    pane.resize(160, 120); // and when it overflows again, in the viewport's corner
    QApplication::processEvents();
    ASSERT_TRUE(pane.minimap()->isVisible());
    EXPECT_TRUE(pane.view()->rect().contains(pane.minimap()->geometry()));
    EXPECT_GT(pane.minimap()->geometry().top(), pane.view()->viewport()->height() / 2);
}

TEST(DiagramSceneTest, MinimapShowsWhenThePlanOverflowsAndMovesTheView) {
    PlanDocument document;
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")).ok());
    DiagramPane pane(&document);
    pane.resize(800, 600);
    pane.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&pane));
    DiagramView &view = *pane.view();
    MinimapWidget &minimap = *pane.minimap();

    view.fitToWindow();
    QApplication::processEvents();
    EXPECT_FALSE(minimap.isVisible());

    view.setZoom(2.0);
    EXPECT_TRUE(minimap.isVisible());
    // A click on the minimap's picture of the scene's centre centres the view there.
    const QPointF sceneCentre = pane.scene()->sceneRect().center();
    const QPoint click = minimap.sceneToMap().map(sceneCentre).toPoint();
    QTest::mouseClick(&minimap, Qt::LeftButton, Qt::NoModifier, click);
    const QPointF shown = view.mapToScene(view.viewport()->rect().center());
    EXPECT_NEAR(shown.x(), sceneCentre.x(), 4.0);
    EXPECT_NEAR(shown.y(), sceneCentre.y(), 4.0);
}

} // namespace
} // namespace yalta::editor::diagram

namespace yalta::editor::diagram {
namespace {

// Issue 15, item 4: an action added at the end of one branch leaves the other branch's
// items as they were (the same items, the same boxes), where a relayout by position
// would have given every item after the insertion another node's box.
TEST(DiagramSceneTest, AnEditLeavesTheItemsOfUnrelatedNodesUntouched) {
    test::PlanFiles files;
    PlanDocument document;
    DiagramPane pane(&document);
    const std::string plan = "(class step (kind atomic))\n"
                             "(action a step) (action b step) (action c step) (action d step)\n"
                             "(action e step) (action x step)\n"
                             "(plan p (params) (seq (par none (seq (act ActAtom a) (act ActAtom b))"
                             " (seq (act ActAtom c) (act ActAtom d))) (act ActAtom e)))\n";
    ASSERT_TRUE(document.load(files.write(QStringLiteral("two.yalta"), plan)).ok());
    DiagramScene &scene = *pane.scene();
    const std::vector<std::string> unrelated = {"0.0.1.0", "0.0.1.1"};
    std::vector<NodeItem *> items;
    std::vector<NodeBox> boxes;
    for (const std::string &id : unrelated) {
        ASSERT_NE(scene.nodeItem(id), nullptr) << id;
        items.push_back(scene.nodeItem(id));
        boxes.push_back(scene.nodeItem(id)->box());
    }
    const std::size_t before = scene.nodeItems().size();

    lang::Node act;
    act.kind = lang::NodeKind::Act;
    act.name.text = "x";
    document.undoStack()->push(new commands::InsertNodesCommand(&document, "0.0.0", 2, {act}));
    ASSERT_EQ(scene.nodeItems().size(), before + 1);
    ASSERT_NE(scene.nodeItem("0.0.0.2"), nullptr);
    EXPECT_EQ(scene.nodeItem("0.0.0.2")->box().title, "x");
    for (std::size_t i = 0; i < unrelated.size(); ++i) {
        EXPECT_EQ(scene.nodeItem(unrelated[i]), items[i]) << unrelated[i];
        EXPECT_TRUE(scene.nodeItem(unrelated[i])->box().drawsAs(boxes[i])) << unrelated[i];
    }
    document.undoStack()->undo();
    EXPECT_EQ(scene.nodeItems().size(), before);
    EXPECT_EQ(scene.nodeItem("0.0.0.2"), nullptr);
    for (std::size_t i = 0; i < unrelated.size(); ++i)
        EXPECT_EQ(scene.nodeItem(unrelated[i]), items[i]) << unrelated[i];
}

} // namespace
} // namespace yalta::editor::diagram
