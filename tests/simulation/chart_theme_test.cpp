// issue 18: the Simulation chart follows the dark theme on screen and exports on light
// paper (item 11); its row labels stay when zooming in time, and the default layout of a
// 1280x720 screen shows eight of its rows (item 12).

#include "editor/class_library_dock.h"
#include "editor/properties_dock.h"
#include "editor/theme_chooser.h"
#include "simulation/chart_view.h"
#include "simulation_fixture.h"

#include <QCoreApplication>
#include <QFile>
#include <QGraphicsSimpleTextItem>
#include <QImage>
#include <QScrollBar>
#include <QTest>

namespace yalta::simulation::test {

namespace {

class ChartThemeTest : public SimulationFixture {
protected:
    void TearDown() override {
        if (m_window)
            m_window->themeChooser()->setTheme(editor::ThemeChooser::Theme::System);
    }
    editor::ThemeChooser *theme() const { return m_window->themeChooser(); }
    // The text items of the label column: the rows' labels.
    std::vector<QGraphicsSimpleTextItem *> labels() const {
        std::vector<QGraphicsSimpleTextItem *> found;
        for (QGraphicsItem *item : chart()->labelColumn()->childItems())
            if (auto *text = dynamic_cast<QGraphicsSimpleTextItem *>(item))
                found.push_back(text);
        return found;
    }
};

} // namespace

TEST_F(ChartThemeTest, inTheDarkThemeTheChartIsDarkAndItsExportLight) {
    openFile(planPath("connecteurs.yalta"));
    simulate(false);
    ASSERT_GT(chart()->backgroundBrush().color().lightness(), 200);
    theme()->setTheme(editor::ThemeChooser::Theme::Dark);
    QCoreApplication::processEvents(); // the palette reaches the scenes through posted events
    EXPECT_TRUE(chart()->dark());
    EXPECT_LT(chart()->backgroundBrush().color().lightness(), 80);
    ASSERT_FALSE(labels().empty());
    for (QGraphicsSimpleTextItem *label : labels())
        EXPECT_GT(label->brush().color().lightness(), 180) << label->text().toStdString();
    // The result is still drawn, restyled.
    EXPECT_FALSE(bars(ChartBarItem::Kind::Action).empty());
    // What the view paints: a dark corner.
    ChartView *view = dock()->chartView();
    const QImage shot = view->viewport()->grab().toImage();
    const QColor corner = shot.pixelColor(shot.width() - 3, shot.height() - 3);
    EXPECT_LT(corner.lightness(), 80) << corner.name().toStdString();

    const QString svg = m_files.path(QStringLiteral("chart.svg"));
    QString error;
    ASSERT_TRUE(dock()->exportTo(svg, &error)) << error.toStdString();
    QFile file(svg);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    EXPECT_TRUE(text.contains("#ffffff")) << "the light paper";
    EXPECT_FALSE(text.contains("#1e1f22")) << "no dark background";
    const QString png = m_files.path(QStringLiteral("chart.png"));
    ASSERT_TRUE(dock()->exportTo(png, &error)) << error.toStdString();
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(image.pixelColor(image.width() - 2, image.height() - 2).lightness(), 200);
    // Back on screen, dark.
    EXPECT_LT(chart()->backgroundBrush().color().lightness(), 80);
}

TEST_F(ChartThemeTest, theRowLabelsStayAtTheLeftEdgeWhenZoomingInTime) {
    openFile(planPath("connecteurs.yalta"));
    m_window->resize(1280, 720);
    simulate(false);
    ChartView *view = dock()->chartView();
    view->fitTime();
    ASSERT_FALSE(labels().empty());
    QGraphicsSimpleTextItem *label = labels().front();
    const double before = view->mapFromScene(label->scenePos()).x();
    EXPECT_EQ(view->horizontalScrollBar()->value(), view->horizontalScrollBar()->minimum());
    for (int i = 0; i < 6; ++i)
        view->zoomIn();
    // Scrolled on in time (the zoom keeps the middle's time in the middle) ...
    ASSERT_GT(view->horizontalScrollBar()->value(), view->horizontalScrollBar()->minimum());
    view->horizontalScrollBar()->setValue(view->horizontalScrollBar()->maximum() / 2);
    ASSERT_GT(view->mapToScene(0, 0).x(), chart()->timeOrigin());
    // ... and the labels are where they were, over the bars that scroll under them.
    labels(); // the column was laid out again: look the label up anew
    label = labels().front();
    EXPECT_NEAR(view->mapFromScene(label->scenePos()).x(), before, 1.0);
    EXPECT_NEAR(view->mapFromScene(QPointF(chart()->labelColumn()->scenePos())).x(), 0.0, 1.0);
    EXPECT_GT(chart()->labelColumn()->zValue(), 0.0);
    // An export still puts the labels at the left of the paper.
    const QString svg = m_files.path(QStringLiteral("zoomed.svg"));
    ASSERT_TRUE(dock()->exportTo(svg));
    EXPECT_NEAR(view->mapFromScene(labels().front()->scenePos()).x(), before, 1.0);
}

TEST_F(ChartThemeTest, theDefaultLayoutOfA1280By720ScreenShowsEightRowsOfTheChart) {
    openFile(planPath("connecteurs.yalta"));
    m_window->resize(1280, 720);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    simulate(false);
    dock()->raise();
    QCoreApplication::processEvents();
    ChartView *view = dock()->chartView();
    ASSERT_GE(chart()->rows().size(), 8u);
    // Eight rows of 22 px under the 28 px time axis.
    EXPECT_GE(view->viewport()->height(), ChartScene::kAxisHeight + 8 * ChartScene::kRowHeight)
        << "viewport " << view->viewport()->height() << ", dock " << dock()->height() << ", window "
        << m_window->height() << ", central's least "
        << m_window->centralWidget()->minimumSizeHint().height() << ", properties' least "
        << m_window->propertiesDock()->minimumSizeHint().height() << ", class library's least "
        << m_window->classLibraryDock()->minimumSizeHint().height();
}

} // namespace yalta::simulation::test
