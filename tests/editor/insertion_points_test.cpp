// The diagram's drop targets, computed from the layout alone (fixed-pitch text measure).

#include "editor/diagram/insertion_marks_item.h"
#include "editor/diagram/insertion_points.h"
#include "editor/diagram/layout_engine.h"
#include "tests/editor/example_plans.h"

#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>

namespace yalta::editor::diagram {
namespace {

using Kind = commands::InsertionTarget::Kind;
using commands::InsertionTarget;

DiagramLayout layoutOf(const lang::Program &program) {
    const FixedPitchMeasure measure;
    LayoutEngine engine(measure);
    return engine.layoutPlan(program);
}

const QRectF &rectOf(const DiagramLayout &layout, const std::string &id) {
    const int index = layout.find(id);
    EXPECT_GE(index, 0) << id;
    return layout.boxes.at(static_cast<std::size_t>(std::max(index, 0))).rect;
}

const InsertionPoint *pointFor(const std::vector<InsertionPoint> &points,
                               const InsertionTarget &target) {
    for (const InsertionPoint &point : points)
        if (point.target == target)
            return &point;
    return nullptr;
}

class InsertionPointsTest : public ::testing::Test {
protected:
    lang::Program m_sync =
        test::loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta"));
    lang::Program m_every =
        test::loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta"));
};

TEST_F(InsertionPointsTest, ASeqHasOneBeforeEachInstructionAndOneAfterTheLast) {
    const DiagramLayout layout = layoutOf(m_sync);
    const std::vector<InsertionPoint> points = insertionPoints(layout);
    // root seq: 2; the par's fork: 4 slots; three branches of two actions: 3 each.
    EXPECT_EQ(points.size(), 2u + 4u + 9u);

    const QRectF act1 = rectOf(layout, "0.0.0.0"), act2 = rectOf(layout, "0.0.0.1");
    const InsertionPoint *before = pointFor(points, {Kind::Instruction, "0.0.0", 0});
    const InsertionPoint *between = pointFor(points, {Kind::Instruction, "0.0.0", 1});
    const InsertionPoint *after = pointFor(points, {Kind::Instruction, "0.0.0", 2});
    ASSERT_TRUE(before && between && after);
    // On the arrow between act1 and act2: centred, halfway down the gap.
    EXPECT_DOUBLE_EQ(between->at.x(), act1.center().x());
    EXPECT_DOUBLE_EQ(between->at.y(), (act1.bottom() + act2.top()) / 2);
    EXPECT_DOUBLE_EQ(before->at.y(), act1.top() - 13);
    EXPECT_DOUBLE_EQ(after->at.y(), act2.bottom() + 13);
    // The plan's own seq: above the par and below it.
    const QRectF par = rectOf(layout, "0.0");
    EXPECT_EQ(pointFor(points, {Kind::Instruction, "0", 0})->at, QPointF(par.center().x(), -13));
    EXPECT_EQ(pointFor(points, {Kind::Instruction, "0", 1})->at,
              QPointF(par.center().x(), par.bottom() + 13));
}

TEST_F(InsertionPointsTest, AParHasANewBranchSlotOnItsForkBesideEachBranch) {
    const DiagramLayout layout = layoutOf(m_sync);
    const std::vector<InsertionPoint> points = insertionPoints(layout);
    const NodeBox &par = layout.boxes.at(static_cast<std::size_t>(layout.find("0.0")));
    const QRectF b0 = rectOf(layout, "0.0.0"), b1 = rectOf(layout, "0.0.1"),
                 b2 = rectOf(layout, "0.0.2");
    const double fork = par.bars.front().center().y();
    EXPECT_EQ(pointFor(points, {Kind::Branch, "0.0", 0})->at, QPointF(b0.left() - 14, fork));
    EXPECT_EQ(pointFor(points, {Kind::Branch, "0.0", 1})->at,
              QPointF((b0.right() + b1.left()) / 2, fork));
    EXPECT_EQ(pointFor(points, {Kind::Branch, "0.0", 2})->at,
              QPointF((b1.right() + b2.left()) / 2, fork));
    EXPECT_EQ(pointFor(points, {Kind::Branch, "0.0", 3})->at, QPointF(b2.right() + 14, fork));
    EXPECT_EQ(pointFor(points, {Kind::Branch, "0.0", 4}), nullptr);
}

TEST_F(InsertionPointsTest, CondAltTqAndEmptyBodies) {
    const DiagramLayout layout = layoutOf(m_every);
    const std::vector<InsertionPoint> points = insertionPoints(layout);
    // The cond (0.1.0.1): three branches, four slots on its fan line, below its mark.
    const NodeBox &cond = layout.boxes.at(static_cast<std::size_t>(layout.find("0.1.0.1")));
    const double fan = cond.markers.front().bottom() + 12;
    for (std::size_t slot = 0; slot < 4; ++slot) {
        const InsertionPoint *point = pointFor(points, {Kind::Branch, "0.1.0.1", slot});
        ASSERT_NE(point, nullptr) << slot;
        EXPECT_DOUBLE_EQ(point->at.y(), fan);
        EXPECT_TRUE(cond.rect.adjusted(-14, 0, 14, 0).contains(point->at)) << slot;
    }
    // Its otherwise branch holds only `nothing`: one point, on it, that replaces it.
    const InsertionPoint *body = pointFor(points, {Kind::Body, "0.1.0.1.2", 0});
    ASSERT_NE(body, nullptr);
    EXPECT_EQ(body->at, rectOf(layout, "0.1.0.1.2.0").center());
    EXPECT_EQ(pointFor(points, {Kind::Instruction, "0.1.0.1.2", 0}), nullptr);
    // The alt inside it: two slots per side and between, and its empty second branch.
    EXPECT_NE(pointFor(points, {Kind::Branch, "0.1.0.1.1.0", 2}), nullptr);
    EXPECT_NE(pointFor(points, {Kind::Body, "0.1.0.1.1.0.1", 0}), nullptr);
    // The tq's body is a seq like any other: before its first instruction, inside the frame.
    const InsertionPoint *loopStart = pointFor(points, {Kind::Instruction, "0.1.0", 0});
    ASSERT_NE(loopStart, nullptr);
    EXPECT_TRUE(rectOf(layout, "0.1").contains(loopStart->at));
    EXPECT_LT(loopStart->at.y(), rectOf(layout, "0.1.0").top());
}

TEST_F(InsertionPointsTest, PointsOfEveryExampleAreDistinctAndTheNearestIsPicked) {
    for (const QString &path : test::examplePlans()) {
        const std::vector<InsertionPoint> points =
            insertionPoints(layoutOf(test::loadExample(path)));
        ASSERT_FALSE(points.empty()) << path.toStdString();
        for (std::size_t i = 0; i < points.size(); ++i) {
            // A point picks itself even with neighbours around it.
            EXPECT_EQ(nearestInsertionPoint(points, points[i].at + QPointF(1, 1), 18),
                      static_cast<int>(i))
                << path.toStdString() << " " << points[i].target.containerId;
        }
    }
    const std::vector<InsertionPoint> points = insertionPoints(layoutOf(m_sync));
    EXPECT_EQ(nearestInsertionPoint(points, QPointF(-1000, -1000), 18), -1);
}

TEST_F(InsertionPointsTest, TheMarksPaintEveryPointAndLightTheHighlightedOne) {
    const std::vector<InsertionPoint> points = insertionPoints(layoutOf(m_sync));
    QGraphicsScene scene;
    auto *marks = new InsertionMarksItem;
    scene.addItem(marks);
    marks->setPoints(points);
    marks->setHighlighted(4);
    EXPECT_EQ(marks->highlighted(), 4);
    const QRectF area = marks->boundingRect();
    QImage image(area.size().toSize(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    scene.render(&painter, QRectF(QPointF(0, 0), area.size()), area);
    painter.end();
    auto pixel = [&](QPointF at) {
        return image.pixelColor((at - area.topLeft()).toPoint());
    };
    // Every point shows a mark; the highlighted one in the full colour, the others pale.
    for (std::size_t i = 0; i < points.size(); ++i)
        EXPECT_NE(pixel(points[i].at), QColor(Qt::white)) << i;
    EXPECT_LT(pixel(points[4].at).red(), 60);
    EXPECT_GT(pixel(points[5].at).red(), 150);
    // New points clear the highlight.
    marks->setPoints({});
    EXPECT_EQ(marks->highlighted(), -1);
    EXPECT_TRUE(marks->boundingRect().isEmpty() || marks->boundingRect().width() <= 4);
}

} // namespace
} // namespace yalta::editor::diagram
