#include "app/studio/main_window.h"
#include "editor/plan_document.h"
#include "editor/recent_files.h"
#include "editor/theme_chooser.h"
#include "tests/editor/plan_files.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTabBar>
#include <QUndoStack>
#include <functional>
#include <gtest/gtest.h>

namespace yalta::studio {
namespace {

namespace test = editor::test;

QAction *action(const MainWindow &window, const char *name) {
    auto *found = window.findChild<QAction *>(QString::fromLatin1(name));
    EXPECT_NE(found, nullptr) << name;
    return found;
}

// The entries of the recent-files menu as it shows: the files, then the Clear entry.
QStringList recentEntries(editor::RecentFiles &recent) {
    emit recent.menu()->aboutToShow();
    QStringList paths;
    for (QAction *entry : recent.menu()->actions())
        if (entry->data().isValid())
            paths.append(entry->data().toString());
    return paths;
}

TEST(MainWindowFilesTest, NewAndCloseGiveAnEmptyValidPlan) {
    test::PlanFiles files;
    MainWindow window;
    // A window starts with the new plan.
    EXPECT_EQ(window.document()->text(), editor::PlanDocument::newPlanText());
    EXPECT_EQ(window.document()->errorCount(), 0);
    EXPECT_TRUE(window.document()->program().plan.has_value());

    for (const char *name : {"newAction", "closeAction"}) {
        ASSERT_TRUE(
            window.openFile(files.write(QStringLiteral("plan.yalta"), test::kValidPlan)).ok());
        action(window, name)->trigger();

        EXPECT_TRUE(window.document()->filePath().isEmpty()) << name;
        EXPECT_EQ(window.document()->text(), editor::PlanDocument::newPlanText()) << name;
        EXPECT_TRUE(window.document()->diagnostics().empty()) << name;
        EXPECT_FALSE(window.document()->isModified()) << name;
        EXPECT_EQ(window.document()->undoStack()->count(), 0) << name;
        EXPECT_TRUE(window.windowTitle().startsWith(QStringLiteral("untitled[*]"))) << name;
    }
    EXPECT_EQ(action(window, "newAction")->shortcuts(),
              QKeySequence::keyBindings(QKeySequence::New));
    EXPECT_EQ(action(window, "closeAction")->shortcuts(),
              QKeySequence::keyBindings(QKeySequence::Close));
}

TEST(MainWindowFilesTest, RecentFilesAreMostRecentFirstAndAtMostTen) {
    test::PlanFiles files;
    MainWindow window;
    window.recentFiles()->clear();
    QStringList opened;
    for (int i = 0; i < 12; ++i) {
        const QString path = files.write(QStringLiteral("plan%1.yalta").arg(i), test::kValidPlan);
        ASSERT_TRUE(window.openFile(path).ok());
        opened.prepend(path);
    }

    EXPECT_EQ(recentEntries(*window.recentFiles()), opened.mid(0, 10));

    // Opening one again puts it first; the settings keep the list for the next window.
    ASSERT_TRUE(window.openFile(opened.at(5)).ok());
    MainWindow next;
    const QStringList kept = recentEntries(*next.recentFiles());
    ASSERT_EQ(kept.size(), 10);
    EXPECT_EQ(kept.first(), opened.at(5));
    EXPECT_EQ(kept.at(1), opened.at(0));
}

TEST(MainWindowFilesTest, ChoosingARecentFileOpensIt) {
    test::PlanFiles files;
    MainWindow window;
    window.recentFiles()->clear();
    const QString path = files.write(QStringLiteral("plan.yalta"), test::kValidPlan);
    ASSERT_TRUE(window.openFile(path).ok());
    action(window, "newAction")->trigger();
    ASSERT_TRUE(window.document()->filePath().isEmpty());

    emit window.recentFiles()->menu()->aboutToShow();
    window.recentFiles()->menu()->actions().first()->trigger();

    EXPECT_EQ(window.document()->filePath(), path);
}

TEST(MainWindowFilesTest, AMissingRecentFileIsDroppedWithAMessage) {
    test::PlanFiles files;
    MainWindow window;
    window.recentFiles()->clear();
    const QString kept = files.write(QStringLiteral("kept.yalta"), test::kValidPlan);
    const QString gone = files.write(QStringLiteral("gone.yalta"), test::kValidPlan);
    ASSERT_TRUE(window.openFile(kept).ok());
    ASSERT_TRUE(window.openFile(gone).ok());
    action(window, "newAction")->trigger();
    ASSERT_TRUE(QFile::remove(gone));

    emit window.recentFiles()->menu()->aboutToShow();
    QAction *entry = window.recentFiles()->menu()->actions().first();
    ASSERT_EQ(entry->data().toString(), gone);
    entry->trigger();

    EXPECT_TRUE(window.document()->filePath().isEmpty()); // nothing opened
    EXPECT_TRUE(window.statusBar()->currentMessage().contains(gone))
        << window.statusBar()->currentMessage().toStdString();
    EXPECT_EQ(recentEntries(*window.recentFiles()), QStringList{kept});
}

TEST(MainWindowFilesTest, TheThemeIsAppliedAndRemembered) {
    const QPalette before = QApplication::palette();
    {
        MainWindow window;
        action(window, "darkThemeAction")->trigger();
        EXPECT_LT(QApplication::palette().color(QPalette::Window).lightness(), 100);
        EXPECT_GT(QApplication::palette().color(QPalette::WindowText).lightness(), 150);
        EXPECT_TRUE(action(window, "darkThemeAction")->isChecked());
        action(window, "lightThemeAction")->trigger();
        EXPECT_GT(QApplication::palette().color(QPalette::Window).lightness(), 200);
        action(window, "darkThemeAction")->trigger();
    }
    {
        MainWindow window;
        window.readSettings();
        EXPECT_EQ(window.themeChooser()->theme(), editor::ThemeChooser::Theme::Dark);
        EXPECT_TRUE(action(window, "darkThemeAction")->isChecked());
        action(window, "systemThemeAction")->trigger(); // leave the others the system's
    }
    QApplication::setPalette(before);
}

// gui.md §5: tooltips on every control.
TEST(MainWindowFilesTest, EveryControlHasATooltip) {
    MainWindow window;
    QStringList missing;
    for (QWidget *widget : window.findChildren<QWidget *>()) {
        const bool control =
            qobject_cast<QAbstractButton *>(widget) || qobject_cast<QLineEdit *>(widget)
            || qobject_cast<QComboBox *>(widget) || qobject_cast<QAbstractSpinBox *>(widget)
            || qobject_cast<QAbstractItemView *>(widget) || qobject_cast<QPlainTextEdit *>(widget);
        // A combo box's own line edit and list, a spin box's edit, a line edit's clear
        // button are parts of it.
        const bool part = qobject_cast<QComboBox *>(widget->parentWidget())
                          || qobject_cast<QLineEdit *>(widget->parentWidget())
                          || qobject_cast<QAbstractSpinBox *>(widget->parentWidget())
                          || qobject_cast<QTabBar *>(widget->parentWidget())
                          || widget->objectName().startsWith(QStringLiteral("qt_"));
        if (control && !part && widget->toolTip().isEmpty())
            missing.append(QStringLiteral("%1 %2").arg(
                QString::fromLatin1(widget->metaObject()->className()), widget->objectName()));
    }
    EXPECT_TRUE(missing.isEmpty()) << missing.join(QStringLiteral(", ")).toStdString();
}

// gui.md §5: keyboard access to every command, by a shortcut or a menu mnemonic.
TEST(MainWindowFilesTest, EveryMenuCommandIsReachableByKeyboard) {
    MainWindow window;
    QStringList missing;
    std::function<void(QMenu *)> visit = [&](QMenu *menu) {
        emit menu->aboutToShow();
        for (QAction *entry : menu->actions()) {
            if (entry->isSeparator())
                continue;
            if (entry->menu())
                visit(entry->menu());
            if (entry->shortcut().isEmpty() && !entry->text().contains(QLatin1Char('&')))
                missing.append(entry->text());
        }
    };
    for (QAction *top : window.menuBar()->actions()) {
        EXPECT_TRUE(top->text().contains(QLatin1Char('&'))) << top->text().toStdString();
        if (top->menu())
            visit(top->menu());
    }
    EXPECT_TRUE(missing.isEmpty()) << missing.join(QStringLiteral(", ")).toStdString();
}

} // namespace
} // namespace yalta::studio
