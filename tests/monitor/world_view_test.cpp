// The world view of Run mode (gui.md §3) on the report's §4.1 plan in the embedded world:
// it draws what the world reports — the arms end at the meeting place, holding their
// connectors — and the drawing scales to the dock.

#include "monitor/world_canvas.h"
#include "monitor/world_view.h"
#include "tests/monitor/run_fixture.h"

#include <QImage>
#include <cmath>

namespace yalta::monitor::test {
namespace {

const WorldCanvas::Body *find(const std::vector<WorldCanvas::Body> &bodies,
                              const std::string &name) {
    for (const WorldCanvas::Body &b : bodies)
        if (b.name == name)
            return &b;
    return nullptr;
}

class WorldViewTest : public RunFixture {
protected:
    WorldCanvas *canvas() const { return run()->worldView()->canvas(); }
};

TEST_F(WorldViewTest, afterTheConnectorAssemblyTheArmsAreDrawnAtTheMeetingPlace) {
    startFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    // Before the run: every body with a position, the cell (a mere container) aside.
    std::vector<WorldCanvas::Body> before = canvas()->bodies();
    EXPECT_EQ(before.size(), 5u);
    EXPECT_EQ(find(before, "cellule"), nullptr);
    ASSERT_NE(find(before, "bras1"), nullptr);
    EXPECT_TRUE(find(before, "bras1")->effector);
    EXPECT_EQ(find(before, "bras1")->reach, 1.0);
    EXPECT_FALSE(find(before, "male")->effector);

    ASSERT_TRUE(session()->clock().runToEnd());
    const std::vector<WorldCanvas::Body> after = canvas()->bodies();
    for (const char *arm : {"bras1", "bras2"}) {
        const WorldCanvas::Body *b = find(after, arm);
        ASSERT_NE(b, nullptr) << arm;
        // What the view draws is what the world reports, and that is the meeting place.
        const expr::Vec3 reported =
            std::get<expr::Vec3>(*session()->kb().read(std::string(arm) + ".position"));
        EXPECT_EQ(b->position, reported) << arm;
        EXPECT_LT(std::hypot(b->position.x - 0.4, b->position.y, b->position.z - 0.3), 0.06)
            << arm << " at " << expr::valueText(b->position);
        EXPECT_EQ(b->holding, session()->world().holding(arm)) << arm;
        // The reach is measured from where the arm started.
        ASSERT_TRUE(b->base.has_value());
        EXPECT_EQ(*b->base, find(before, arm)->position);
    }
    EXPECT_EQ(find(after, "bras1")->holding, "male");
    EXPECT_EQ(find(after, "bras2")->holding, "femelle");

    // Drawn inside each view, and the two arms side by side from above (bras1 at -y).
    canvas()->resize(600, 300);
    canvas()->layoutViews();
    const expr::Vec3 arm1 = find(after, "bras1")->position;
    const expr::Vec3 arm2 = find(after, "bras2")->position;
    EXPECT_TRUE(canvas()->topRect().contains(canvas()->topPoint(arm1)));
    EXPECT_TRUE(canvas()->sideRect().contains(canvas()->sidePoint(arm1)));
    EXPECT_GT(canvas()->topPoint(arm1).y(), canvas()->topPoint(arm2).y() - 1e-9);
    // Wide: the views are side by side; tall: one above the other.
    EXPECT_LT(canvas()->topRect().right(), canvas()->sideRect().left());
    canvas()->resize(300, 600);
    canvas()->layoutViews();
    EXPECT_LT(canvas()->topRect().bottom(), canvas()->sideRect().top());
    EXPECT_TRUE(canvas()->sideRect().contains(canvas()->sidePoint(arm2)));

    // The effector's disc is painted where the view says it is.
    canvas()->resize(600, 300);
    const QImage image = canvas()->grab().toImage();
    const QPointF at = canvas()->topPoint(arm1) * canvas()->devicePixelRatioF();
    const QColor pixel = image.pixelColor(at.toPoint());
    EXPECT_GT(pixel.blue(), pixel.red() + 60) << pixel.name().toStdString();
}

// issue 18, item 12: the labels stay inside their view and clear of the marks, at the
// meeting place too where four bodies crowd (the arms holding their connectors).
TEST_F(WorldViewTest, theLabelsStayInsideTheirViewAndOffTheMarks) {
    startFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    for (bool end : {false, true}) {
        if (end) {
            ASSERT_TRUE(session()->clock().runToEnd());
        }
        for (const QSize size : {QSize(600, 300), QSize(320, 200), QSize(300, 600)}) {
            canvas()->resize(size);
            canvas()->layoutViews();
            const std::vector<WorldCanvas::Body> all = canvas()->bodies();
            for (bool top : {true, false}) {
                const QRectF view = top ? canvas()->topRect() : canvas()->sideRect();
                const std::vector<WorldCanvas::Label> labels = canvas()->labels(all, top);
                ASSERT_FALSE(labels.empty());
                std::size_t named = 0;
                for (const WorldCanvas::Label &label : labels) {
                    // Names are joined by commas, or one a line when that is too wide.
                    named += static_cast<std::size_t>(label.text.count(QLatin1Char(','))
                                                      + label.text.count(QLatin1Char('\n')) + 1);
                    const std::string where = label.text.toStdString() + (end ? " at the end" : "")
                                              + (top ? " from above " : " from the side ")
                                              + std::to_string(size.width()) + "x"
                                              + std::to_string(size.height());
                    EXPECT_TRUE(view.contains(label.box)) << where;
                    for (const WorldCanvas::Body &b : all)
                        EXPECT_FALSE(label.box.intersects(canvas()->markRect(b, top)))
                            << where << " covers " << b.name;
                }
                EXPECT_EQ(named, all.size()); // every body is named once
            }
        }
    }
}

} // namespace
} // namespace yalta::monitor::test
