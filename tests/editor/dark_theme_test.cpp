// issue 18, item 11: View ▸ Theme ▸ Dark reaches the diagram canvas and the tables; the
// status colours stay apart on dark; exports keep the light paper (docs/decisions.md).

#include "app/studio/main_window.h"
#include "editor/diagnostics_dock.h"
#include "editor/diagram/diagram_export.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/theme_chooser.h"
#include "tests/editor/plan_files.h"

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QFile>
#include <QImage>
#include <QListWidget>
#include <QPainter>
#include <QTest>
#include <gtest/gtest.h>

namespace yalta::editor::test {
namespace {

using diagram::BoxShape;
using diagram::DiagramScene;
using diagram::NodeItem;

bool isDark(const QColor &colour) {
    return colour.lightness() < 80;
}
bool isLight(const QColor &colour) {
    return colour.lightness() > 200;
}

class DarkThemeTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_window.openFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta")).ok());
        m_window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_window));
    }
    // The other tests keep the palette they started with.
    void TearDown() override { m_window.themeChooser()->setTheme(ThemeChooser::Theme::System); }

    // Chosen from the View menu, as the user does.
    void choose(const char *action) {
        auto *theme = m_window.findChild<QAction *>(QString::fromLatin1(action));
        ASSERT_NE(theme, nullptr) << action;
        theme->trigger();
        // The application palette reaches the widgets and scenes through posted events.
        QCoreApplication::processEvents();
    }
    DiagramScene *scene() const { return m_window.diagramPane()->scene(); }
    NodeItem *firstAction() const {
        for (NodeItem *item : scene()->nodeItems())
            if (item->box().shape == BoxShape::Atomic || item->box().shape == BoxShape::Composite)
                return item;
        return nullptr;
    }
    // The colour painted inside a node's box, near its right edge (clear of its text).
    QColor paintedInside(NodeItem *item) const {
        const QRectF box = item->box().rect;
        QImage image(box.size().toSize() + QSize(8, 8), QImage::Format_ARGB32);
        image.fill(Qt::magenta);
        QPainter painter(&image);
        scene()->render(&painter, QRectF(image.rect()), box.adjusted(-4, -4, 4, 4));
        painter.end();
        return image.pixelColor(image.width() - 12, image.height() / 2 + 6);
    }

    studio::MainWindow m_window;
};

TEST_F(DarkThemeTest, theDiagramCanvasAndItsBoxesTurnDarkAndBackToLight) {
    ASSERT_TRUE(isLight(scene()->backgroundBrush().color()));
    NodeItem *action = firstAction();
    ASSERT_NE(action, nullptr);
    EXPECT_TRUE(isLight(paintedInside(action))) << paintedInside(action).name().toStdString();

    choose("darkThemeAction");
    EXPECT_TRUE(scene()->dark());
    EXPECT_TRUE(isDark(scene()->backgroundBrush().color()))
        << scene()->backgroundBrush().color().name().toStdString();
    EXPECT_TRUE(isDark(scene()->style().fill(std::nullopt)));
    EXPECT_TRUE(isDark(paintedInside(action))) << paintedInside(action).name().toStdString();
    // The ink that writes the boxes' names reads on them.
    EXPECT_GT(scene()->style().ink().lightness() - scene()->style().fill(std::nullopt).lightness(),
              120);

    choose("lightThemeAction");
    EXPECT_FALSE(scene()->dark());
    EXPECT_TRUE(isLight(scene()->backgroundBrush().color()));
    EXPECT_TRUE(isLight(paintedInside(action)));
}

TEST_F(DarkThemeTest, onDarkTheStatusesKeepTheirHuesAndStayApart) {
    choose("darkThemeAction");
    const diagram::DiagramStyle &style = scene()->style();
    const QColor running = style.fill(exec::NodeStatus::Running);
    const QColor trapped = style.fill(exec::NodeStatus::Trapped);
    const QColor done = style.fill(exec::NodeStatus::Done);
    for (const QColor &fill : {running, trapped, done}) {
        EXPECT_TRUE(isDark(fill)) << fill.name().toStdString();
        EXPECT_GT(style.ink().lightness() - fill.lightness(), 120) << fill.name().toStdString();
    }
    // Green runs, red is trapped: their borders say it brightly.
    const QColor runningBorder = style.border(exec::NodeStatus::Running);
    const QColor trappedBorder = style.border(exec::NodeStatus::Trapped);
    EXPECT_GT(runningBorder.green(), runningBorder.red() + 60);
    EXPECT_GT(trappedBorder.red(), trappedBorder.green() + 60);
    EXPECT_GT(runningBorder.lightness(), 110);
    EXPECT_GT(trappedBorder.lightness(), 110);
    EXPECT_NE(running, trapped);
    EXPECT_NE(running, done);
    EXPECT_NE(trapped, done);
}

TEST_F(DarkThemeTest, theTablesTakeTheDarkBase) {
    choose("darkThemeAction");
    auto *list = m_window.diagnosticsDock()->findChild<QListWidget *>();
    ASSERT_NE(list, nullptr);
    EXPECT_TRUE(isDark(list->palette().color(QPalette::Base)));
    EXPECT_TRUE(isLight(list->palette().color(QPalette::Text)));
    // What is painted, not only what the palette says.
    const QImage shot = list->viewport()->grab().toImage();
    ASSERT_FALSE(shot.isNull());
    const QColor corner = shot.pixelColor(shot.width() - 3, shot.height() - 3);
    EXPECT_TRUE(isDark(corner)) << corner.name().toStdString();
}

TEST_F(DarkThemeTest, anExportInDarkIsStillOnLightPaper) {
    choose("darkThemeAction");
    ASSERT_TRUE(isDark(scene()->backgroundBrush().color()));
    PlanFiles files;
    const QString svg = files.path(QStringLiteral("plan.svg"));
    ASSERT_TRUE(diagram::exportSvg(*scene(), svg).ok());
    QFile file(svg);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    EXPECT_TRUE(text.contains("#fcfcfd")) << "the light paper";
    EXPECT_FALSE(text.contains("#1e1f22")) << "no dark background";
    EXPECT_FALSE(text.contains("#2b2d30")) << "no dark box";

    const QImage png = diagram::renderScene(*scene(), 1.0);
    EXPECT_TRUE(isLight(png.pixelColor(2, 2))) << png.pixelColor(2, 2).name().toStdString();
    // And the screen is dark again afterwards.
    EXPECT_TRUE(scene()->dark());
    EXPECT_TRUE(isDark(scene()->backgroundBrush().color()));
}

} // namespace
} // namespace yalta::editor::test
