// The text view's left margin: a marker on each line that carries a diagnostic, red for
// an error and amber for a warning, its messages as the tooltip; none on the other lines;
// line numbers, the margin as wide as the last one needs.

#include "editor/line_margin.h"
#include "editor/plan_document.h"
#include "editor/text_view.h"
#include "tests/editor/plan_files.h"

#include <QHelpEvent>
#include <QImage>
#include <QTest>
#include <QTextBlock>
#include <QToolTip>
#include <algorithm>
#include <gtest/gtest.h>
#include <map>

namespace yalta::editor {
namespace {

// An instance of an unknown class (an error) and a condition and a class nothing uses
// (warnings), each on a line of its own.
const std::string kFlawedPlan = "(condition spare (held \"x\"))\n"
                                "(class step (kind atomic) (duration 1 3))\n"
                                "(action act1 nosuch)\n"
                                "(plan p (params) (seq (act ActAtom act1)))\n";

// Whether the margin's row at y holds a pixel of about that colour left of x.
bool rowHasColour(const QImage &image, int y, int x, const QColor &colour) {
    for (int i = 0; i < std::min(x, image.width()); ++i) {
        const QColor pixel = image.pixelColor(i, y);
        if (std::abs(pixel.red() - colour.red()) < 24
            && std::abs(pixel.green() - colour.green()) < 24
            && std::abs(pixel.blue() - colour.blue()) < 24)
            return true;
    }
    return false;
}

class TextMarginTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_document.load(m_files.write(QStringLiteral("flawed.yalta"), kFlawedPlan)).ok());
        ASSERT_TRUE(m_document.syntaxOk());
        for (const lang::Diagnostic &d : m_document.diagnostics()) {
            const bool error = d.severity == lang::Severity::Error;
            m_lines[d.pos.line] = m_lines[d.pos.line] || error;
            if (d.message.find("nosuch") != std::string::npos)
                m_errorLine = d.pos.line;
        }
        ASSERT_GT(m_errorLine, 1);
        ASSERT_TRUE(m_lines[m_errorLine]);
        // Some line has a warning only, and some line has none.
        ASSERT_TRUE(std::any_of(m_lines.begin(), m_lines.end(),
                                [](const auto &line) { return !line.second; }));
        ASSERT_LT(m_lines.size(), static_cast<std::size_t>(m_view.blockCount()));
        m_view.resize(600, 400);
        m_view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_view));
    }

    // The vertical middle of a line, in the viewport's (and the margin's) coordinates.
    int middleOf(int line) const {
        QTextCursor cursor(m_view.document()->findBlockByNumber(line - 1));
        return m_view.cursorRect(cursor).center().y();
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    TextView m_view{&m_document};
    std::map<int, bool> m_lines; // the lines with a diagnostic: true when one is an error
    int m_errorLine = 0;
};

TEST_F(TextMarginTest, MarksTheLinesThatCarryADiagnosticAndNoOther) {
    std::vector<int> expected;
    for (const auto &[line, error] : m_lines)
        expected.push_back(line);
    EXPECT_EQ(m_view.markedLines(), expected);
    EXPECT_TRUE(m_view.diagnosticsOnLine(m_errorLine)
                    .startsWith(QStringLiteral("error: unknown class 'nosuch'")))
        << m_view.diagnosticsOnLine(m_errorLine).toStdString();
    for (int line = 1; line <= m_view.blockCount(); ++line) {
        const auto found = m_lines.find(line);
        const QString messages = m_view.diagnosticsOnLine(line);
        if (found == m_lines.end()) {
            EXPECT_TRUE(messages.isEmpty()) << "line " << line;
        } else if (!found->second) {
            EXPECT_TRUE(messages.startsWith(QStringLiteral("warning: "))) << "line " << line;
        }
    }
}

TEST_F(TextMarginTest, TheMarkersArePaintedRedAndAmberBesideTheirLines) {
    LineMargin *margin = m_view.margin();
    ASSERT_NE(margin, nullptr);
    EXPECT_TRUE(margin->isVisible());
    EXPECT_EQ(margin->width(), m_view.marginWidth());
    const QImage image = margin->grab().toImage();
    const qreal scale = image.devicePixelRatio();
    const int markerColumn = static_cast<int>(m_view.fontMetrics().height() * scale);
    const QColor red(0xd0, 0x20, 0x20), amber(0xd0, 0x90, 0x00);
    const auto row = [&](int line) {
        return static_cast<int>(middleOf(line) * scale);
    };
    for (int line = 1; line <= m_view.blockCount(); ++line) {
        const auto found = m_lines.find(line);
        const bool error = found != m_lines.end() && found->second;
        const bool warning = found != m_lines.end() && !found->second;
        EXPECT_EQ(rowHasColour(image, row(line), markerColumn, red), error) << "line " << line;
        EXPECT_EQ(rowHasColour(image, row(line), markerColumn, amber), warning) << "line " << line;
    }
}

TEST_F(TextMarginTest, TheMarkersTooltipIsItsLinesMessages) {
    EXPECT_EQ(m_view.lineAt(middleOf(m_errorLine)), m_errorLine);
    EXPECT_EQ(m_view.lineAt(middleOf(1)), 1);
    LineMargin *margin = m_view.margin();
    const auto hover = [margin](int y) {
        const QPoint at(2, y);
        QHelpEvent help(QEvent::ToolTip, at, margin->mapToGlobal(at));
        QCoreApplication::sendEvent(margin, &help);
    };
    // Over a line without diagnostics there is none (asked first: a tooltip, once shown,
    // hides on a timer).
    int plain = 1;
    while (m_lines.count(plain))
        ++plain;
    ASSERT_FALSE(QToolTip::isVisible());
    hover(middleOf(plain));
    EXPECT_FALSE(QToolTip::isVisible());
    hover(middleOf(m_errorLine));
    EXPECT_TRUE(QToolTip::isVisible());
    EXPECT_EQ(QToolTip::text(), m_view.diagnosticsOnLine(m_errorLine));
    QToolTip::hideText();
}

TEST_F(TextMarginTest, TheMarkersFollowTheirLinesAsTheUserTypes) {
    QTextCursor top(m_view.document());
    top.insertText(QStringLiteral("; a new first line\n"));
    EXPECT_TRUE(m_view.diagnosticsOnLine(m_errorLine + 1)
                    .startsWith(QStringLiteral("error: unknown class 'nosuch'")));
    EXPECT_TRUE(m_view.diagnosticsOnLine(1).isEmpty());
}

TEST_F(TextMarginTest, TheMarginGrowsWithTheLineCount) {
    const int narrow = m_view.marginWidth();
    ASSERT_LT(m_view.blockCount(), 10);
    std::string longPlan = kFlawedPlan;
    for (int i = 0; i < 120; ++i)
        longPlan = "; filler\n" + longPlan;
    ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("long.yalta"), longPlan)).ok());
    ASSERT_GE(m_view.blockCount(), 100);
    EXPECT_GT(m_view.marginWidth(), narrow);
    EXPECT_EQ(m_view.margin()->width(), m_view.marginWidth());
    // The text starts right of the margin.
    EXPECT_GE(m_view.viewport()->geometry().left(), m_view.marginWidth());
}

} // namespace
} // namespace yalta::editor
