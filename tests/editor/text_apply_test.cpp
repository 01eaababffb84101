#include "editor/diagram/diagram_scene.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"
#include "editor/text_pane.h"
#include "editor/text_view.h"
#include "tests/editor/plan_files.h"

#include <QAction>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

// The valid plan with a second instance, whose act is what the tests add by text.
const std::string kTwoActions = "(class step (kind atomic) (duration 1 3))\n"
                                "(action act1 step)\n"
                                "(action act2 step)\n"
                                "(plan p (params) (seq (act ActAtom act1) (act ActAtom act2)))\n";

class TextApplyTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("plan.yalta"), kTwoActions)).ok());
        m_original = m_document.text();
        ASSERT_NE(m_document.findNode("0.1"), nullptr);
    }

    void typeText(const std::string &text) {
        m_pane.view()->setPlainText(QString::fromStdString(text));
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    DiagramPane m_diagram{&m_document};
    TextPane m_pane{&m_document};
    std::string m_original;
};

TEST_F(TextApplyTest, TheViewIsEditableAndApplyIsOnlyEnabledWithEdits) {
    EXPECT_FALSE(m_pane.view()->isReadOnly());
    EXPECT_FALSE(m_pane.applyAction()->isEnabled());
    EXPECT_EQ(m_pane.applyAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Return));

    m_pane.view()->moveCursor(QTextCursor::End);
    QTest::keyClicks(m_pane.view(), QStringLiteral("; more"));

    EXPECT_TRUE(m_pane.view()->hasUnappliedEdits());
    EXPECT_TRUE(m_pane.applyAction()->isEnabled());
    EXPECT_FALSE(m_pane.notice().isEmpty());
}

TEST_F(TextApplyTest, AValidTextReplacesTheProgramInOneUndoableCommand) {
    // One action fewer: the second act goes, the instance stays (a warning, no error).
    std::string edited = m_original;
    const std::string secondAct = " (act ActAtom act2)";
    ASSERT_NE(edited.find(secondAct), std::string::npos);
    edited.erase(edited.find(secondAct), secondAct.size());
    typeText(edited);
    const int before = m_document.undoStack()->count();

    ASSERT_TRUE(m_pane.apply());

    EXPECT_EQ(m_document.undoStack()->count(), before + 1);
    EXPECT_EQ(m_document.findNode("0.1"), nullptr);
    EXPECT_EQ(m_document.errorCount(), 0);
    EXPECT_TRUE(m_document.isModified());
    EXPECT_FALSE(m_pane.view()->hasUnappliedEdits());
    EXPECT_EQ(m_pane.view()->toPlainText().toStdString(), m_document.text());
    EXPECT_EQ(m_diagram.scene()->nodeItem("0.1"), nullptr); // the diagram follows

    m_document.undoStack()->undo();

    EXPECT_EQ(m_document.text(), m_original);
    EXPECT_NE(m_document.findNode("0.1"), nullptr);
    EXPECT_NE(m_diagram.scene()->nodeItem("0.1"), nullptr);
    EXPECT_FALSE(m_document.isModified());

    m_document.undoStack()->redo();
    EXPECT_EQ(m_document.findNode("0.1"), nullptr);
}

TEST_F(TextApplyTest, ATextWithErrorsChangesNothingAndUnderlinesEachError) {
    std::string edited = m_original;
    const std::string name = "ActAtom act2";
    ASSERT_NE(edited.find(name), std::string::npos);
    edited.replace(edited.find(name), name.size(), "ActAtom ghost");
    typeText(edited);
    const int line = test::lineOf(edited, "ghost");
    ASSERT_GT(line, 0);

    EXPECT_FALSE(m_pane.apply());

    EXPECT_EQ(m_document.text(), m_original);
    EXPECT_EQ(m_document.undoStack()->count(), 0);
    EXPECT_NE(m_diagram.scene()->nodeItem("0.1"), nullptr); // the last good plan
    EXPECT_TRUE(m_pane.view()->hasUnappliedEdits());        // the text is kept
    EXPECT_TRUE(m_pane.notice().contains(QStringLiteral("1 error")))
        << m_pane.notice().toStdString();
    // The error is underlined where the checker puts it, on the unknown name.
    const std::string lineText = edited.substr(0, edited.find("ghost"));
    const int column = static_cast<int>(edited.find("ghost") - lineText.rfind('\n'));
    const int position = m_pane.view()->positionOf(line, column);
    EXPECT_TRUE(m_pane.view()->diagnosticsAt(position).contains(QStringLiteral("ghost")))
        << m_pane.view()->diagnosticsAt(position).toStdString();
    EXPECT_TRUE(m_pane.view()->diagnosticsAt(0).isEmpty());
}

TEST_F(TextApplyTest, ASyntaxErrorIsRefusedToo) {
    typeText(m_original + "(plan");

    EXPECT_FALSE(m_pane.apply());

    EXPECT_EQ(m_document.text(), m_original);
    EXPECT_TRUE(m_document.syntaxOk());
    EXPECT_TRUE(m_pane.notice().contains(QStringLiteral("error"))) << m_pane.notice().toStdString();
}

TEST_F(TextApplyTest, AnEditElsewhereKeepsUnappliedTextUntilApplyOrRevert) {
    m_pane.view()->moveCursor(QTextCursor::End);
    QTest::keyClicks(m_pane.view(), QStringLiteral("; mine"));
    const QString typed = m_pane.view()->toPlainText();

    // Another view edits the document: replacing the text stands for any command.
    std::string other = m_original;
    other.replace(other.find("ActAtom act2"), 12, "ActAtom act1");
    m_document.replaceText(other);

    EXPECT_EQ(m_pane.view()->toPlainText(), typed);
    EXPECT_TRUE(m_pane.view()->isBehind());
    EXPECT_TRUE(m_pane.notice().contains(QStringLiteral("changed elsewhere")))
        << m_pane.notice().toStdString();

    m_pane.revert();

    EXPECT_FALSE(m_pane.view()->hasUnappliedEdits());
    EXPECT_FALSE(m_pane.view()->isBehind());
    EXPECT_TRUE(m_pane.notice().isEmpty());
    EXPECT_EQ(m_pane.view()->toPlainText().toStdString(), m_document.text());
}

TEST_F(TextApplyTest, DocumentDiagnosticsAreUnderlinedWhenLoaded) {
    const std::string bad = "(class step (kind atomic) (duration 1 3))\n"
                            "(action act1 step)\n"
                            "(plan p (params) (seq (act ActAtom ghost)))\n";
    ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("bad.yalta"), bad)).ok());
    ASSERT_EQ(m_document.errorCount(), 1);
    const auto error = *std::find_if(
        m_document.diagnostics().begin(), m_document.diagnostics().end(),
        [](const lang::Diagnostic &d) { return d.severity == lang::Severity::Error; });

    const int position = m_pane.view()->positionOf(error.pos.line, error.pos.column);

    EXPECT_TRUE(m_pane.view()->diagnosticsAt(position).startsWith(QStringLiteral("error: ")));
}

} // namespace
} // namespace yalta::editor
