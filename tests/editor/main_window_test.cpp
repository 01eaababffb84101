#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "editor/diagnostics_dock.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "editor/text_view.h"
#include "tests/editor/plan_files.h"

#include <QAction>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QTest>
#include <QTextBlock>
#include <gtest/gtest.h>

namespace yalta::studio {
namespace {

using editor::DiagnosticsDock;
namespace test = editor::test;

TEST(MainWindowTest, TitleNamesTheFile) {
    test::PlanFiles files;
    MainWindow window;
    EXPECT_TRUE(window.windowTitle().startsWith(QStringLiteral("untitled[*]")));

    ASSERT_TRUE(window.openFile(files.write(QStringLiteral("valid.yalta"), test::kValidPlan)).ok());

    EXPECT_EQ(window.windowTitle(), QStringLiteral("valid.yalta[*] — YALTA Studio"));
    EXPECT_FALSE(window.isWindowModified());
    // The diagram and the text view share the middle of the window.
    ASSERT_NE(window.centralWidget(), nullptr);
    EXPECT_TRUE(window.centralWidget()->isAncestorOf(window.textView()));
    EXPECT_TRUE(window.centralWidget()->isAncestorOf(window.diagramPane()));
    auto *counts = window.findChild<QLabel *>(QStringLiteral("countsLabel"));
    ASSERT_NE(counts, nullptr);
    EXPECT_EQ(counts->text(), QStringLiteral("0 errors, 0 warnings"));
}

TEST(MainWindowTest, StatusBarCountsErrorsAndWarnings) {
    test::PlanFiles files;
    MainWindow window;
    ASSERT_TRUE(
        window.openFile(files.write(QStringLiteral("bad.yalta"), test::kUnknownClassPlan)).ok());
    const int errors = window.document()->errorCount();
    const int warnings = window.document()->warningCount();
    ASSERT_GE(errors, 1);
    auto *counts = window.findChild<QLabel *>(QStringLiteral("countsLabel"));
    ASSERT_NE(counts, nullptr);
    const QString expected =
        (errors == 1 ? QStringLiteral("1 error") : QStringLiteral("%1 errors").arg(errors))
        + QStringLiteral(", ")
        + (warnings == 1 ? QStringLiteral("1 warning")
                         : QStringLiteral("%1 warnings").arg(warnings));
    EXPECT_EQ(counts->text(), expected);
}

TEST(MainWindowTest, ClickingADiagnosticMovesTheTextCursorThere) {
    test::PlanFiles files;
    MainWindow window;
    ASSERT_TRUE(
        window.openFile(files.write(QStringLiteral("bad.yalta"), test::kUnknownClassPlan)).ok());
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));

    const lang::Diagnostics &all = window.document()->diagnostics();
    int row = 0;
    while (row < static_cast<int>(all.size())
           && all[static_cast<std::size_t>(row)].message.find("nosuch") == std::string::npos)
        ++row;
    ASSERT_LT(row, static_cast<int>(all.size()));
    const lang::Diagnostic &error = all[static_cast<std::size_t>(row)];
    auto *list = window.diagnosticsDock()->findChild<QListWidget *>();
    ASSERT_NE(list, nullptr);
    ASSERT_EQ(list->count(), static_cast<int>(all.size()));
    window.textView()->moveCursor(QTextCursor::End);
    QSignalSpy activated(window.diagnosticsDock(), &DiagnosticsDock::diagnosticActivated);

    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(row)).center());

    ASSERT_EQ(activated.count(), 1);
    const QTextCursor cursor = window.textView()->textCursor();
    EXPECT_EQ(cursor.blockNumber() + 1, error.pos.line);
    EXPECT_EQ(cursor.positionInBlock() + 1, error.pos.column); // the plan text is ASCII
    EXPECT_TRUE(cursor.block().text().contains(QStringLiteral("nosuch")));
}

// issue 18: the window's minimum was 1290x720; with a frame and a panel it must fit a
// 1280x720 screen. (The Simulation dock's one row of controls set the width, the class
// library's fields the height.)
TEST(MainWindowTest, FitsA1280By720Screen) {
    MainWindow window;
    ASSERT_TRUE(
        window.openFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/every_construct.yalta")).ok());
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    const QSize least = window.minimumSizeHint();
    EXPECT_LE(least.width(), 1280);
    EXPECT_LE(least.height(), 660) << "room for the title bar and a panel";
}

TEST(MainWindowTest, ActionsHaveTheStandardShortcuts) {
    MainWindow window;
    auto *open = window.findChild<QAction *>(QStringLiteral("openAction"));
    auto *quit = window.findChild<QAction *>(QStringLiteral("quitAction"));
    auto *about = window.findChild<QAction *>(QStringLiteral("aboutAction"));
    ASSERT_NE(open, nullptr);
    ASSERT_NE(quit, nullptr);
    ASSERT_NE(about, nullptr);
    EXPECT_EQ(open->shortcuts(), QKeySequence::keyBindings(QKeySequence::Open));
    const QList<QKeySequence> standardQuit = QKeySequence::keyBindings(QKeySequence::Quit);
    EXPECT_EQ(quit->shortcuts(), standardQuit.isEmpty()
                                     ? QList<QKeySequence>{QKeySequence(Qt::CTRL | Qt::Key_Q)}
                                     : standardQuit);
}

TEST(MainWindowTest, RemembersTheDockLayout) {
    {
        MainWindow window;
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        window.diagnosticsDock()->toggleViewAction()->trigger();
        ASSERT_TRUE(window.diagnosticsDock()->isHidden());
        window.close();
    }
    {
        MainWindow window;
        EXPECT_FALSE(window.diagnosticsDock()->isHidden());
        window.readSettings();
        EXPECT_TRUE(window.diagnosticsDock()->isHidden());
        window.diagnosticsDock()->show();
        window.close(); // leave the default layout for the other tests
    }
}

TEST(MainWindowTest, ScreenshotWritesAPngOfTheWindow) {
    test::PlanFiles files;
    MainWindow window;
    ASSERT_TRUE(window.openFile(files.write(QStringLiteral("valid.yalta"), test::kValidPlan)).ok());
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    const QString path = files.path(QStringLiteral("shot.png"));

    const Status saved = saveScreenshot(window, path);

    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_GT(QFileInfo(path).size(), 0);
    QImage image;
    ASSERT_TRUE(image.load(path, "PNG"));
    EXPECT_EQ(image.size(), window.size() * window.devicePixelRatio());
}

TEST(MainWindowTest, ScreenshotReportsAnUnwritablePath) {
    MainWindow window;
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    const Status saved = saveScreenshot(window, QStringLiteral("/nonexistent-folder/shot.png"));
    ASSERT_FALSE(saved.ok());
    EXPECT_NE(saved.error().find("/nonexistent-folder/shot.png"), std::string::npos);
}

} // namespace
} // namespace yalta::studio
