#include "editor/commands/insert_nodes_command.h"
#include "editor/plan_document.h"
#include "editor/text_view.h"
#include "tests/editor/plan_files.h"

#include <QScrollBar>
#include <QTextBlock>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

// A file with a syntax error is shown as it is, which lets the test choose its text: a
// comment with a character outside the BMP (two UTF-16 units, one code point).
class TextViewTest : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string text = "; \xF0\x9F\x98\x80 ab\n"
                                 "(class step (kind atomic)\n"
                                 "(action act1\n";
        ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("view.yalta"), text)).ok());
        ASSERT_FALSE(m_document.syntaxOk());
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    TextView m_view{&m_document};
};

TEST_F(TextViewTest, GoToLineCountsColumnsInCodePoints) {
    m_view.goToLine(1, 4); // ';' ' ' '😀' then the space before "ab"
    EXPECT_EQ(m_view.textCursor().blockNumber(), 0);
    EXPECT_EQ(m_view.textCursor().positionInBlock(), 4);
    EXPECT_EQ(m_view.textCursor().block().text().mid(m_view.textCursor().positionInBlock()),
              QStringLiteral(" ab"));
}

TEST_F(TextViewTest, GoToLineClampsToTheText) {
    m_view.goToLine(2, 999);
    EXPECT_EQ(m_view.textCursor().blockNumber(), 1);
    EXPECT_TRUE(m_view.textCursor().atBlockEnd());

    m_view.goToLine(999, 1);
    EXPECT_EQ(m_view.textCursor().blockNumber(), m_view.blockCount() - 1);

    m_view.goToLine(0, 0);
    EXPECT_EQ(m_view.textCursor().position(), 0);
}

TEST_F(TextViewTest, ReloadsWhenTheDocumentChanges) {
    ASSERT_TRUE(
        m_document.load(m_files.write(QStringLiteral("valid.yalta"), test::kValidPlan)).ok());
    EXPECT_EQ(m_view.toPlainText(), QString::fromStdString(m_document.text()));
}

} // namespace
} // namespace yalta::editor

namespace yalta::editor {
namespace {

// A plan of a hundred actions in one sequence, shown in a view small enough to scroll.
class TextViewFollowsTheChange : public ::testing::Test {
protected:
    void SetUp() override {
        std::string text = "(class step (kind atomic))\n";
        std::string seq = "(plan p (params) (seq";
        for (int i = 0; i < 100; ++i) {
            text += "(action a" + std::to_string(i) + " step)\n";
            seq += " (act ActAtom a" + std::to_string(i) + ")";
        }
        ASSERT_TRUE(
            m_document.load(m_files.write(QStringLiteral("long.yalta"), text + seq + "))\n")).ok());
        m_view.resize(500, 200);
        m_view.show();
        m_view.goToLine(250, 5); // in the plan's term, after its 100 declarations
        m_lineAtCursor = m_view.textCursor().block().text();
        m_scroll = m_view.verticalScrollBar()->value();
        ASSERT_GT(m_scroll, 0);
    }
    void insertActionAt(int index) {
        lang::Node act;
        act.kind = lang::NodeKind::Act;
        act.name.text = "a7";
        m_document.undoStack()->push(
            new commands::InsertNodesCommand(&m_document, "0", index, {act}));
        ASSERT_EQ(m_view.toPlainText(), QString::fromStdString(m_document.text()));
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    TextView m_view{&m_document};
    QString m_lineAtCursor;
    int m_scroll = 0;
};

TEST_F(TextViewFollowsTheChange, anEditAfterTheCursorLeavesTheCursorAndTheScrollAlone) {
    const int position = m_view.textCursor().position();
    insertActionAt(99);
    EXPECT_EQ(m_view.textCursor().position(), position);
    EXPECT_EQ(m_view.textCursor().block().text(), m_lineAtCursor);
    EXPECT_EQ(m_view.verticalScrollBar()->value(), m_scroll);
    // The document's change is not the view's to undo.
    EXPECT_FALSE(m_view.document()->isUndoAvailable());
}

TEST_F(TextViewFollowsTheChange, anEditBeforeTheCursorKeepsItOnItsLineAndKeepsTheScroll) {
    const int block = m_view.textCursor().blockNumber();
    insertActionAt(0);
    EXPECT_EQ(m_view.textCursor().block().text(), m_lineAtCursor);
    EXPECT_EQ(m_view.textCursor().blockNumber(), block + 1);
    EXPECT_EQ(m_view.verticalScrollBar()->value(), m_scroll);
    m_document.undoStack()->undo();
    EXPECT_EQ(m_view.toPlainText(), QString::fromStdString(m_document.text()));
    EXPECT_EQ(m_view.textCursor().block().text(), m_lineAtCursor);
    EXPECT_EQ(m_view.textCursor().blockNumber(), block);
}

} // namespace
} // namespace yalta::editor
