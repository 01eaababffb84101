// The KB view of Run mode (gui.md §3): the tree along `contains` with attributes, the
// facts and variables, live; its edits go through the RunSession, are typed, refused with
// the reason, logged as operator edits, and seen by the rules and the plan.

#include "editor/theme_chooser.h"
#include "monitor/alarm_dock.h"
#include "monitor/kb_view.h"
#include "monitor/trace_dock.h"
#include "tests/monitor/run_fixture.h"

#include <QCoreApplication>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTreeWidget>

namespace yalta::monitor::test {
namespace {

using exec::NodeStatus;

class KbViewTest : public RunFixture {
protected:
    KbView *view() const { return run()->kbView(); }
    // The operator rows of the signal trace.
    QStringList operatorRows() const {
        QStringList rows;
        QTableWidget *trace = run()->traceDock()->table();
        for (int row = 0; row < trace->rowCount(); ++row)
            if (trace->item(row, 2)->text() == QStringLiteral("operator"))
                rows << trace->item(row, 3)->text();
        return rows;
    }
};

TEST_F(KbViewTest, aTrappedPreconditionIsFixedFromTheViewAndRedoRunsThePlanOn) {
    // bras1 is not free: take's precondition fails and the action traps.
    start(kFetch, armWorld("[0.5, 0, 0]", "[]"));
    EXPECT_FALSE(session()->clock().runToEnd());
    ASSERT_EQ(statusOf("0.1"), NodeStatus::Trapped);
    EXPECT_EQ(view()->factItem(R"((free "bras1"))"), nullptr);

    const Status fixed = view()->addFact(QStringLiteral(R"((free "bras1"))"));
    ASSERT_TRUE(fixed.ok()) << fixed.error();
    EXPECT_NE(view()->factItem(R"((free "bras1"))"), nullptr);
    EXPECT_TRUE(operatorRows().contains(QStringLiteral(R"(add (free "bras1"))")));
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Trapped); // the operator still decides

    ASSERT_TRUE(click(QStringLiteral("redo_take")));
    EXPECT_TRUE(session()->clock().runToEnd());
    EXPECT_EQ(statusOf("0.1"), NodeStatus::Done);
    view()->refreshNow();
    EXPECT_NE(view()->factItem(R"((holds "bras1" "male"))"), nullptr);
    EXPECT_EQ(view()->factItem(R"((free "bras1"))"), nullptr); // take's effect removed it
}

TEST_F(KbViewTest, theTreeFollowsContainsAndItsValuesFollowTheRun) {
    start(kFetch, R"({"classes": {"room": {}, "arm": {"attributes": {"speed": 0.5}}, "thing": {}},
  "objects": {"cell": {"class": "room", "contains": ["bras1", "male"]},
              "bras1": {"class": "arm", "effector": true, "position": [0, 0, 0], "reach": 2.0},
              "male": {"class": "thing", "position": [0.5, 0, 0]}},
  "facts": [["free", "bras1"]], "variables": {"battery": 80}})");
    QTreeWidgetItem *position = view()->valueItem("bras1.position");
    ASSERT_NE(position, nullptr);
    EXPECT_EQ(position->text(1), QStringLiteral("(vec 0 0 0)"));
    // bras1 is inside cell; its class gives it its speed.
    QTreeWidgetItem *arm = position->parent();
    EXPECT_EQ(arm->text(0), QStringLiteral("bras1"));
    EXPECT_EQ(arm->parent()->text(0), QStringLiteral("cell"));
    ASSERT_NE(view()->valueItem("bras1.speed"), nullptr);
    EXPECT_EQ(view()->valueItem("bras1.speed")->text(1), QStringLiteral("0.5"));
    ASSERT_NE(view()->valueItem("battery"), nullptr);
    EXPECT_EQ(view()->valueItem("battery")->text(1), QStringLiteral("80"));

    EXPECT_TRUE(session()->clock().runToEnd());
    view()->refreshNow();
    // The same row, updated in place.
    EXPECT_EQ(view()->valueItem("bras1.position"), position);
    EXPECT_EQ(position->text(1), QStringLiteral("(vec 0.5 0 0)"));
}

TEST_F(KbViewTest, valuesAreTypedAndABadOneIsRefusedWithTheReason) {
    start(kFetch, armWorld());
    EXPECT_FALSE(view()->setValue("bras1.position", QStringLiteral("3")).ok());
    EXPECT_TRUE(view()->feedback()->text().contains(QStringLiteral("holds a vector")))
        << view()->feedback()->text().toStdString();
    const Status unclosed = view()->setValue("male.position", QStringLiteral("(vec 0.5 0"));
    ASSERT_FALSE(unclosed.ok());
    EXPECT_NE(unclosed.error().find("column"), std::string::npos) << unclosed.error();
    const Status bareName = view()->setValue("owner", QStringLiteral("bras1"));
    ASSERT_FALSE(bareName.ok());
    EXPECT_NE(bareName.error().find("\"bras1\""), std::string::npos) << bareName.error();
    EXPECT_FALSE(view()->addFact(QStringLiteral(R"((nosuch "x"))")).ok());
    EXPECT_FALSE(view()->addFact(QStringLiteral(R"((free "bras1" "male"))")).ok());
    EXPECT_EQ(session()->kb().read("male.position"),
              std::optional<expr::Value>(expr::Vec3{0.5, 0, 0}));

    // Expressions are evaluated over the KB; a new variable appears in the view.
    ASSERT_TRUE(view()->setValue("battery", QStringLiteral("(+ 40 2)")).ok());
    EXPECT_EQ(session()->kb().read("battery"), std::optional<expr::Value>(42.0));
    ASSERT_NE(view()->valueItem("battery"), nullptr);
    EXPECT_EQ(view()->valueItem("battery")->text(1), QStringLiteral("42"));
    // Editing the cell is the same edit; a refused one puts the row back.
    QTreeWidgetItem *male = view()->valueItem("male.position");
    ASSERT_NE(male, nullptr);
    male->setText(1, QStringLiteral("(vec 0.4 0 0)"));
    EXPECT_EQ(session()->kb().read("male.position"),
              std::optional<expr::Value>(expr::Vec3{0.4, 0, 0}));
    view()->valueItem("male.position")->setText(1, QStringLiteral("\"left\""));
    EXPECT_EQ(view()->valueItem("male.position")->text(1), QStringLiteral("(vec 0.4 0 0)"));
    EXPECT_TRUE(view()->feedback()->text().startsWith(QStringLiteral("Refused")));
}

// issue 18: numbers for reading, the exact value in the tooltip and in the editor.
TEST_F(KbViewTest, numbersAreShownForReadingAndEditedExactly) {
    start(kFetch, armWorld());
    ASSERT_TRUE(view()->setValue("battery", QStringLiteral("-0.25000000000000006")).ok());
    QTreeWidgetItem *battery = view()->valueItem("battery");
    ASSERT_NE(battery, nullptr);
    EXPECT_EQ(battery->text(1), QStringLiteral("-0.25"));
    EXPECT_EQ(battery->toolTip(1), QStringLiteral("-0.25000000000000006"));
    // The editor opens on the exact value; closing it unchanged is no edit.
    QTreeWidget *tree = view()->tree();
    tree->setCurrentItem(battery, 1);
    tree->editItem(battery, 1);
    auto *editor = tree->findChild<QLineEdit *>();
    ASSERT_NE(editor, nullptr);
    EXPECT_EQ(editor->text(), QStringLiteral("-0.25000000000000006"));
    EXPECT_EQ(session()->kb().read("battery"), std::optional<expr::Value>(-0.25000000000000006));
}

TEST_F(KbViewTest, classesInstancesAndStockAreCreatedAndLogged) {
    start(kFetch, armWorld());
    ASSERT_TRUE(view()->createClass(QStringLiteral("bin"), QString()).ok());
    EXPECT_FALSE(view()->createClass(QStringLiteral("bin"), QString()).ok()); // exists
    EXPECT_FALSE(view()->createClass(QStringLiteral("crate"), QStringLiteral("nosuch")).ok());
    ASSERT_TRUE(
        view()->createInstance(QStringLiteral("tray"), QStringLiteral("bin"), QString()).ok());
    EXPECT_FALSE(view()
                     ->createInstance(QStringLiteral("lost"), QStringLiteral("bin"),
                                      QStringLiteral("nowhere"))
                     .ok());
    EXPECT_EQ(session()->kb().findObject("lost"), nullptr);
    ASSERT_TRUE(session()->kbEdits().setValueText("tray.position", "(vec 0.3 0.3 0)").ok());

    const Status stocked = view()->addStock(QStringLiteral("tray"), QStringLiteral("thing"), 2);
    ASSERT_TRUE(stocked.ok()) << stocked.error();
    const kb::ObjectDef *tray = session()->kb().findObject("tray");
    ASSERT_NE(tray, nullptr);
    EXPECT_EQ(tray->contains, (std::vector<std::string>{"thing_1", "thing_2"}));
    EXPECT_EQ(session()->kb().read("thing_2.position"),
              std::optional<expr::Value>(expr::Vec3{0.3, 0.3, 0}));
    EXPECT_FALSE(view()->addStock(QStringLiteral("tray"), QStringLiteral("nosuch"), 1).ok());
    // The new objects are in the tree, under their stock.
    ASSERT_NE(view()->valueItem("thing_1.position"), nullptr);
    EXPECT_EQ(view()->valueItem("thing_1.position")->parent()->parent()->text(0),
              QStringLiteral("tray"));
    const QStringList rows = operatorRows();
    EXPECT_TRUE(rows.contains(QStringLiteral("class bin")));
    EXPECT_TRUE(rows.contains(QStringLiteral("instance tray : bin")));
    EXPECT_TRUE(rows.contains(QStringLiteral("stock tray +2 thing: thing_1 thing_2")));
    // The plan still runs to its end in the edited KB.
    EXPECT_TRUE(session()->clock().runToEnd());
}

TEST_F(KbViewTest, anEditIsSeenByTheRulesAtOnce) {
    // A manual action waits for the operator: no tick comes, yet its rule sees the edit.
    start(R"((class veille (kind atomic) (params mode)
  (rule low (when (< *battery 20)) (then (alarm "battery low"))))
(action w veille (mode "manual"))
(plan p (params) (seq (act ActAtom w)))
)",
          R"({"objects": {}, "variables": {"battery": 100}})");
    EXPECT_FALSE(session()->clock().runToEnd());
    ASSERT_EQ(statusOf("0.0"), NodeStatus::Running);
    QSignalSpy fired(session(), &RunSession::ruleTriggered);
    const int alarmsBefore = run()->alarmDock()->table()->rowCount();
    ASSERT_TRUE(view()->setValue("battery", QStringLiteral("10")).ok());
    ASSERT_EQ(fired.count(), 1);
    EXPECT_EQ(fired.first().at(2).toString(), QStringLiteral("low"));
    EXPECT_EQ(run()->alarmDock()->table()->rowCount(), alarmsBefore + 1);
}

// issue 18, item 11: in the dark theme the KB view's tree and the trace's table are dark.
TEST_F(KbViewTest, inTheDarkThemeTheTreeAndTheTraceAreDark) {
    start(kFetch, armWorld());
    m_window->themeChooser()->setTheme(editor::ThemeChooser::Theme::Dark);
    QCoreApplication::processEvents(); // the palette reaches the widgets through posted events
    for (QAbstractScrollArea *table : std::initializer_list<QAbstractScrollArea *>{
             view()->tree(), run()->traceDock()->table()}) {
        EXPECT_LT(table->palette().color(QPalette::Base).lightness(), 80);
        const QImage shot = table->viewport()->grab().toImage();
        const QColor corner = shot.pixelColor(shot.width() - 3, shot.height() - 3);
        EXPECT_LT(corner.lightness(), 80) << corner.name().toStdString();
    }
    m_window->themeChooser()->setTheme(editor::ThemeChooser::Theme::System);
    QCoreApplication::processEvents();
    EXPECT_GT(view()->tree()->palette().color(QPalette::Base).lightness(), 200);
}

} // namespace
} // namespace yalta::monitor::test
