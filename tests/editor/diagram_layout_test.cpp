// The layout engine alone, with a fixed-pitch text measure: no fonts, no scene.

#include "editor/diagram/layout_engine.h"
#include "tests/editor/example_plans.h"

#include <gtest/gtest.h>

namespace yalta::editor::diagram {
namespace {

using test::examplePlans;
using test::loadExample;

DiagramLayout layoutOf(const lang::Program &program) {
    const FixedPitchMeasure measure;
    LayoutEngine engine(measure);
    return engine.layoutPlan(program);
}

lang::Program parse(const std::string &text) {
    lang::Analysis analysis = lang::analyze(text);
    EXPECT_FALSE(lang::hasErrors(analysis.diagnostics));
    return std::move(analysis.program);
}

const NodeBox &boxOf(const DiagramLayout &layout, const std::string &id) {
    const int index = layout.find(id);
    EXPECT_GE(index, 0) << id;
    return layout.boxes.at(static_cast<std::size_t>(std::max(index, 0)));
}

bool isAncestor(const std::string &ancestor, const std::string &id) {
    return id.size() > ancestor.size() && id.compare(0, ancestor.size(), ancestor) == 0
           && id[ancestor.size()] == '.';
}

const std::string kSynchronisation =
    "(class step (kind atomic) (duration 1 3))\n"
    "(action act1 step) (action act2 step) (action act3 step)\n"
    "(action act4 step) (action act5 step) (action act6 step)\n"
    "(sync G1 (with act2 act4) (before act1 act5) (before act4 act6))\n"
    "(plan synchronisation (params)\n"
    "  (seq (par G1 (seq (act ActAtom act1) (act ActAtom act2))\n"
    "               (seq (act ActAtom act3) (act ActAtom act4))\n"
    "               (seq (act ActAtom act5) (act ActAtom act6)))))\n";

TEST(DiagramLayoutTest, ParBranchesStandSideBySideAndSeqsGoDown) {
    const DiagramLayout layout = layoutOf(parse(kSynchronisation));

    ASSERT_EQ(layout.boxes.size(), 11u); // seq, par, 3 branch seqs, 6 actions
    EXPECT_EQ(boxOf(layout, "0.0").shape, BoxShape::Par);
    EXPECT_EQ(boxOf(layout, "0.0").bars.size(), 2u); // fork and join
    const QRectF act1 = boxOf(layout, "0.0.0.0").rect, act2 = boxOf(layout, "0.0.0.1").rect;
    const QRectF act3 = boxOf(layout, "0.0.1.0").rect, act5 = boxOf(layout, "0.0.2.0").rect;
    EXPECT_LT(act1.right(), act3.left());
    EXPECT_LT(act3.right(), act5.left());
    EXPECT_DOUBLE_EQ(act1.top(), act3.top());
    EXPECT_LT(act1.bottom(), act2.top());
    EXPECT_DOUBLE_EQ(act1.center().x(), act2.center().x());
    EXPECT_EQ(boxOf(layout, "0.0.0.0").title, "act1");
    EXPECT_EQ(boxOf(layout, "0.0.0.0").subtitle, "step");
    EXPECT_EQ(boxOf(layout, "0.0.0.0").shape, BoxShape::Atomic);
}

TEST(DiagramLayoutTest, SyncRulesJoinTheirActions) {
    const DiagramLayout layout = layoutOf(parse(kSynchronisation));

    ASSERT_EQ(layout.syncs.size(), 3u);
    EXPECT_EQ(layout.syncs[0].kind, lang::SyncKind::With);
    EXPECT_EQ(layout.syncs[0].fromId, "0.0.0.1"); // act2
    EXPECT_EQ(layout.syncs[0].toId, "0.0.1.1");   // act4
    EXPECT_EQ(layout.syncs[1].kind, lang::SyncKind::Before);
    EXPECT_EQ(layout.syncs[1].fromId, "0.0.0.0"); // act1
    EXPECT_EQ(layout.syncs[1].toId, "0.0.2.0");   // act5
    // act4 -> act6 goes from act4's right side to act6's left side, in a straight line.
    const SyncLink &link = layout.syncs[2];
    EXPECT_DOUBLE_EQ(link.from.x(), boxOf(layout, "0.0.1.1").rect.right());
    EXPECT_DOUBLE_EQ(link.to.x(), boxOf(layout, "0.0.2.1").rect.left());
    EXPECT_EQ(link.bend, QPointF(0, 0));
    // act1 -> act5 would run through act3: it arches over it.
    EXPECT_LT(layout.syncs[1].bend.y(), 0);
}

TEST(DiagramLayoutTest, CondAltAndTqCarryTheirCaptions) {
    const lang::Program program =
        parse("(class step (kind atomic))\n"
              "(action a step) (action b step) (action c step)\n"
              "(condition ready (= 1 1)) (condition more (= 1 1))\n"
              "(event go \"go\")\n"
              "(plan p (params)\n"
              "  (seq (react go)\n"
              "       (cond (condition ready) (seq (act ActAtom a)) (condition T) (seq nothing))\n"
              "       (alt 7 (seq (act ActAtom b)) (seq nothing))\n"
              "       (tq (condition more) (seq (act ActAtom c)))))\n");
    const DiagramLayout layout = layoutOf(program);

    EXPECT_EQ(boxOf(layout, "0.0").shape, BoxShape::React);
    EXPECT_EQ(boxOf(layout, "0.0").title, "go");
    auto captionTexts = [&](const std::string &id) {
        std::vector<std::string> texts;
        for (const Caption &caption : boxOf(layout, id).captions)
            texts.push_back(caption.text);
        return texts;
    };
    EXPECT_EQ(captionTexts("0.1"), (std::vector<std::string>{"cond", "ready", "otherwise"}));
    EXPECT_EQ(captionTexts("0.2"),
              (std::vector<std::string>{"alt 7: operator's choice", "1", "2"}));
    EXPECT_EQ(captionTexts("0.3"), (std::vector<std::string>{"tq", "more"}));
    EXPECT_EQ(boxOf(layout, "0.2").captions[1].role, CaptionRole::BranchNumber);
    EXPECT_EQ(boxOf(layout, "0.1").markers.size(), 1u);
    EXPECT_EQ(boxOf(layout, "0.1.1.0").shape, BoxShape::Nothing);
    // The tq's loop goes back up: its last point is above its first.
    const std::vector<Connector> &loop = boxOf(layout, "0.3").connectors;
    ASSERT_EQ(loop.size(), 2u);
    EXPECT_LT(loop[1].points.back().y(), loop[1].points.front().y());
    EXPECT_TRUE(loop[1].arrowHead);
}

TEST(DiagramLayoutTest, EveryExamplePlanHasOneBoxPerNodeInsideItsParentAndNoOverlap) {
    const QStringList plans = examplePlans();
    ASSERT_GE(plans.size(), 6);
    for (const QString &path : plans) {
        SCOPED_TRACE(path.toStdString());
        const DiagramLayout layout = layoutOf(loadExample(path));
        ASSERT_FALSE(layout.boxes.empty());
        for (std::size_t i = 0; i < layout.boxes.size(); ++i) {
            const NodeBox &box = layout.boxes[i];
            EXPECT_EQ(layout.find(box.id), static_cast<int>(i));
            EXPECT_TRUE(layout.bounds.contains(box.rect)) << box.id;
            if (box.parent >= 0) {
                const NodeBox &parent = layout.boxes[static_cast<std::size_t>(box.parent)];
                EXPECT_TRUE(isAncestor(parent.id, box.id)) << box.id;
                EXPECT_TRUE(parent.rect.contains(box.rect)) << box.id << " in " << parent.id;
            }
            for (std::size_t j = i + 1; j < layout.boxes.size(); ++j) {
                const NodeBox &other = layout.boxes[j];
                if (isAncestor(box.id, other.id) || isAncestor(other.id, box.id))
                    continue;
                EXPECT_FALSE(box.rect.intersects(other.rect)) << box.id << " and " << other.id;
            }
        }
    }
}

TEST(DiagramLayoutTest, LayoutIsDeterministic) {
    for (const QString &path : examplePlans()) {
        SCOPED_TRACE(path.toStdString());
        const DiagramLayout first = layoutOf(loadExample(path));
        const DiagramLayout second = layoutOf(loadExample(path));
        ASSERT_EQ(first.boxes.size(), second.boxes.size());
        for (std::size_t i = 0; i < first.boxes.size(); ++i) {
            // Exactly the same numbers, not merely close ones.
            EXPECT_EQ(first.boxes[i].rect.x(), second.boxes[i].rect.x());
            EXPECT_EQ(first.boxes[i].rect.y(), second.boxes[i].rect.y());
            EXPECT_EQ(first.boxes[i].rect.width(), second.boxes[i].rect.width());
            EXPECT_EQ(first.boxes[i].rect.height(), second.boxes[i].rect.height());
        }
        EXPECT_TRUE(first == second);
    }
}

TEST(DiagramLayoutTest, CompositeBodyUsesTheClassLocalInstances) {
    const lang::Program program =
        loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    const lang::ClassDecl *chercher = program.findClass("chercher");
    ASSERT_NE(chercher, nullptr);
    ASSERT_TRUE(chercher->body.has_value());
    const FixedPitchMeasure measure;
    LayoutEngine engine(measure);
    const DiagramLayout layout = engine.layoutTerm(*chercher->body, program, chercher);

    ASSERT_EQ(layout.boxes.size(), 4u);
    EXPECT_EQ(boxOf(layout, "0.1").title, "prendre_objet");
    EXPECT_EQ(boxOf(layout, "0.1").subtitle, "prendre"); // the local instance's class
    EXPECT_EQ(boxOf(layout, "0.1").icon, "grasp");       // from its primitive
}

TEST(DiagramLayoutTest, ActionKindsHaveTheirOwnShapes) {
    const DiagramLayout layout =
        layoutOf(loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")));
    auto shapeOf = [&](const std::string &title) {
        for (const NodeBox &box : layout.boxes)
            if (box.title == title)
                return box.shape;
        ADD_FAILURE() << "no box " << title;
        return BoxShape::Nothing;
    };
    EXPECT_EQ(shapeOf("b1_approche"), BoxShape::Atomic);
    EXPECT_EQ(shapeOf("b2_suivi"), BoxShape::Continuous);
    EXPECT_EQ(shapeOf("mise_en_stock"), BoxShape::Composite);
    EXPECT_EQ(shapeOf("porte_fermee"), BoxShape::React);
}

TEST(DiagramLayoutTest, AProgramWithoutPlanHasAnEmptyLayout) {
    const lang::Program program;
    const DiagramLayout layout = layoutOf(program);
    EXPECT_TRUE(layout.boxes.empty());
    EXPECT_TRUE(layout.syncs.empty());
}

} // namespace
} // namespace yalta::editor::diagram
