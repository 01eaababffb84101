#include "editor/plan_document.h"
#include "editor/text_view.h"
#include "tests/editor/plan_files.h"

#include <QTextBlock>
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
