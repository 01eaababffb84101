// issue 18, item 12: the default layout on a 1280x720 screen gives the text view sixty
// columns and the class library's fields room for their text.

#include "app/studio/main_window.h"
#include "editor/class_library_dock.h"
#include "editor/diagram_pane.h"
#include "editor/palette_dock.h"
#include "editor/properties_dock.h"
#include "editor/text_pane.h"
#include "editor/text_view.h"

#include <QCoreApplication>
#include <QLineEdit>
#include <QListWidget>
#include <QScrollArea>
#include <QTest>
#include <gtest/gtest.h>

namespace yalta::studio {
namespace {

class DefaultLayoutTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_window.openFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta")).ok());
        // What a window manager gives on a 1280x720 screen, less a title bar and a panel.
        m_window.resize(1280, 660);
        m_window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_window));
        QCoreApplication::processEvents();
    }
    MainWindow m_window;
};

TEST_F(DefaultLayoutTest, theTextViewHasSixtyColumns) {
    editor::TextView *text = m_window.textView();
    const int column = text->fontMetrics().averageCharWidth();
    ASSERT_GT(column, 0);
    EXPECT_GE(text->viewport()->width(), 60 * column)
        << text->viewport()->width() / column << " columns";
    // The diagram keeps a fair share beside it, a fifth of the width.
    EXPECT_GE(m_window.diagramPane()->width(), 1280 / 5)
        << "palette " << m_window.paletteDock()->width() << " (least "
        << m_window.paletteDock()->minimumSizeHint().width() << "), properties "
        << m_window.propertiesDock()->width() << " (least "
        << m_window.propertiesDock()->minimumSizeHint().width() << "), text "
        << m_window.textPane()->width() << ", window " << m_window.width();
}

TEST_F(DefaultLayoutTest, theClassLibrarysFieldsShowTheirText) {
    editor::ClassLibraryDock *library = m_window.classLibraryDock();
    ASSERT_NE(library, nullptr);
    auto *list = library->findChild<QListWidget *>(QStringLiteral("classList"));
    ASSERT_NE(list, nullptr);
    ASSERT_GT(list->count(), 0);
    list->setCurrentRow(0);
    QCoreApplication::processEvents();
    for (const char *name : {"Params", "Duration", "Primitive"}) {
        auto *field =
            library->findChild<QLineEdit *>(QStringLiteral("classField_") + QLatin1String(name));
        ASSERT_NE(field, nullptr) << name;
        EXPECT_FALSE(field->text().isEmpty()) << name;
        // Tall enough for a line of text, and wide enough for twenty characters of it.
        EXPECT_GE(field->height(), field->fontMetrics().height() + 4) << name;
        EXPECT_GE(field->width(), 20 * field->fontMetrics().averageCharWidth()) << name;
        // The fields scroll when the column is short: each can be brought into sight.
        auto *scroll = library->findChild<QScrollArea *>();
        ASSERT_NE(scroll, nullptr);
        scroll->ensureWidgetVisible(field);
        EXPECT_FALSE(field->visibleRegion().isEmpty()) << name << " is out of sight";
    }
}

} // namespace
} // namespace yalta::studio
