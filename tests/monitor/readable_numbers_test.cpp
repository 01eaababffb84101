// issue 18, item 13: the world view writes numbers for reading, as the KB view does and
// with the same function (a few significant digits: `-0.25`, not `-0.25000000000000006`),
// and gives the exact value in the tooltip; the KB keeps the exact value.

#include "monitor/kb_view.h"
#include "monitor/value_texts.h"
#include "monitor/world_canvas.h"
#include "monitor/world_view.h"
#include "tests/monitor/run_fixture.h"

#include <QTreeWidgetItem>

namespace yalta::monitor::test {
namespace {

class ReadableNumbersTest : public RunFixture {
protected:
    WorldCanvas *canvas() const { return run()->worldView()->canvas(); }
    const WorldCanvas::Body *body(const std::vector<WorldCanvas::Body> &all,
                                  const std::string &name) const {
        for (const WorldCanvas::Body &b : all)
            if (b.name == name)
                return &b;
        return nullptr;
    }
};

TEST(ValueTexts, numbersForReadingAndExactly) {
    EXPECT_EQ(readableNumberText(-0.25000000000000006), QStringLiteral("-0.25"));
    EXPECT_EQ(readableNumberText(0.1 + 0.2), QStringLiteral("0.3"));
    EXPECT_EQ(readableNumberText(1234.5678), QStringLiteral("1234.57"));
    EXPECT_EQ(exactValueText(expr::Value(-0.25000000000000006)),
              QStringLiteral("-0.25000000000000006"));
    EXPECT_EQ(readableValueText(expr::Value(expr::Vec3{0.1 + 0.2, -0.25000000000000006, 1})),
              QStringLiteral("(vec 0.3 -0.25 1)"));
    EXPECT_EQ(exactValueText(expr::Value(std::string("a"))), QStringLiteral("\"a\""));
}

TEST_F(ReadableNumbersTest, theWorldViewsTooltipReadsAsTheKbViewAndGivesTheExactValue) {
    start(kFetch, armWorld("[-0.25000000000000006, 0.30000000000000004, 0]"));
    canvas()->resize(600, 300);
    canvas()->layoutViews();
    const std::vector<WorldCanvas::Body> all = canvas()->bodies();
    const WorldCanvas::Body *male = body(all, "male");
    ASSERT_NE(male, nullptr);
    // The KB keeps every digit.
    EXPECT_EQ(male->position.x, -0.25000000000000006);

    const QString tip = canvas()->toolTipAt(canvas()->topPoint(male->position));
    const QStringList lines = tip.split(QLatin1Char('\n'));
    ASSERT_GE(lines.size(), 2) << tip.toStdString();
    EXPECT_EQ(lines.first(), QStringLiteral("male at (vec -0.25 0.3 0)")) << tip.toStdString();
    EXPECT_EQ(lines.last(), QStringLiteral("exactly: (vec -0.25000000000000006 "
                                           "0.30000000000000004 0)"))
        << tip.toStdString();
    // The KB view writes the same value the same way.
    run()->kbView()->refreshNow();
    QTreeWidgetItem *row = run()->kbView()->valueItem("male.position");
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->text(1), QStringLiteral("(vec -0.25 0.3 0)"));
    EXPECT_EQ(row->toolTip(1), QStringLiteral("(vec -0.25000000000000006 0.30000000000000004 0)"));

    // An effector's tip gives its reach too; far from every mark, the canvas's own tip.
    const WorldCanvas::Body *arm = body(all, "bras1");
    ASSERT_NE(arm, nullptr);
    const QString armTip = canvas()->toolTipAt(canvas()->sidePoint(arm->position));
    EXPECT_TRUE(armTip.startsWith(QStringLiteral("bras1 at (vec 0 0 0)"))) << armTip.toStdString();
    EXPECT_TRUE(armTip.contains(QStringLiteral("reach 2 m"))) << armTip.toStdString();
    EXPECT_EQ(canvas()->toolTipAt(QPointF(1, 1)), canvas()->toolTip());
}

} // namespace
} // namespace yalta::monitor::test
