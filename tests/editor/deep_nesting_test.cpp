#include "app/studio/main_window.h"
#include "editor/autosave.h"
#include "editor/edit_actions.h"
#include "editor/plan_document.h"
#include "editor/text_pane.h"
#include "editor/text_view.h"
#include "simulation/simulation_request.h"
#include "tests/editor/plan_files.h"

#include <QClipboard>
#include <QFile>
#include <QGuiApplication>
#include <QListWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <memory>

namespace yalta::editor {
namespace {

using studio::MainWindow;

// issue 13: what `yalta check` refuses with this reason, every reader of the studio refuses
// with it too, instead of overflowing the GUI thread's stack.
const std::string kRefusal = "nesting deeper than 10000 levels";

// `(seq ` nested n times: well formed as far as it goes.
std::string nestedSeqs(int n) {
    std::string text;
    text.reserve(static_cast<std::size_t>(n) * 5);
    for (int i = 0; i < n; ++i)
        text += "(seq ";
    return text;
}

// A plan whose term nests 200,000 lists deep.
std::string deepPlan() {
    return "(plan p (params) " + nestedSeqs(200'000) + "\n";
}

// The same depth as instructions on the clipboard.
std::string deepInstructions() {
    return nestedSeqs(200'000);
}

bool mentions(const std::string &text, const std::string &needle) {
    return text.find(needle) != std::string::npos;
}

bool documentRefuses(const PlanDocument &document) {
    for (const lang::Diagnostic &d : document.diagnostics())
        if (mentions(d.message, kRefusal))
            return true;
    return false;
}

class DeepNestingTest : public ::testing::Test {
protected:
    DeepNestingTest() {
        m_window.autosave()->setDirectory(m_autosaveDir.path());
        m_window.setRecoveryPrompt([](const QString &) { return true; });
    }

    test::PlanFiles m_files;
    QTemporaryDir m_autosaveDir;
    MainWindow m_window;
};

TEST_F(DeepNestingTest, OpeningTheFileGivesTheChecksDiagnostic) {
    const QString path = m_files.write(QStringLiteral("deep.yalta"), deepPlan());
    ASSERT_TRUE(m_window.openFile(path).ok());

    EXPECT_TRUE(documentRefuses(*m_window.document()));
    EXPECT_FALSE(m_window.document()->syntaxOk());
    // The diagnostics panel lists it as `yalta check` writes it.
    auto *list = m_window.findChild<QListWidget *>(QStringLiteral("diagnosticsList"));
    ASSERT_NE(list, nullptr);
    ASSERT_GE(list->count(), 1);
    bool listed = false;
    for (int i = 0; i < list->count(); ++i)
        listed = listed || list->item(i)->text().contains(QString::fromStdString(kRefusal));
    EXPECT_TRUE(listed);
}

TEST_F(DeepNestingTest, RunReplayAndSimulateRefuseTheFileWithTheDiagnostic) {
    ASSERT_TRUE(m_window.openFile(m_files.write(QStringLiteral("deep.yalta"), deepPlan())).ok());

    const Status run = m_window.startRun();
    ASSERT_FALSE(run.ok());
    EXPECT_TRUE(mentions(run.error(), kRefusal)) << run.error();
    EXPECT_EQ(m_window.runMode(), nullptr);

    const Status replay = m_window.startReplay(m_files.write(QStringLiteral("t.jsonl"), ""));
    ASSERT_FALSE(replay.ok());
    EXPECT_TRUE(mentions(replay.error(), kRefusal)) << replay.error();

    const Result<simulation::SimulationRequest> simulate =
        simulation::prepareSimulation(*m_window.document(), {});
    ASSERT_FALSE(simulate.ok());
    EXPECT_TRUE(mentions(simulate.error(), kRefusal)) << simulate.error();
}

TEST_F(DeepNestingTest, ApplyTextRefusesTheTextAndKeepsThePlan) {
    ASSERT_TRUE(m_window.openFile(m_files.write(QStringLiteral("p.yalta"), test::kValidPlan)).ok());
    const std::string before = m_window.document()->text();
    m_window.textView()->setPlainText(QString::fromStdString(deepPlan()));

    EXPECT_FALSE(m_window.textPane()->apply());

    EXPECT_EQ(m_window.document()->text(), before);
    EXPECT_TRUE(m_window.textPane()->notice().contains(QStringLiteral("error")));
}

TEST_F(DeepNestingTest, PasteRefusesTheClipboardWithTheReason) {
    ASSERT_TRUE(m_window.openFile(m_files.write(QStringLiteral("p.yalta"), test::kValidPlan)).ok());
    const std::string before = m_window.document()->text();
    QSignalSpy refused(m_window.editActions(), &EditActions::refused);
    QGuiApplication::clipboard()->setText(QString::fromStdString(deepInstructions()));

    EXPECT_FALSE(m_window.editActions()->paste());

    EXPECT_EQ(m_window.document()->text(), before);
    ASSERT_EQ(refused.count(), 1);
    EXPECT_TRUE(refused.at(0).at(0).toString().contains(QString::fromStdString(kRefusal)))
        << refused.at(0).at(0).toString().toStdString();
}

TEST_F(DeepNestingTest, RecoveringADeepAutosaveCopyGivesTheDiagnostic) {
    const QString path = m_files.write(QStringLiteral("p.yalta"), test::kValidPlan);
    ASSERT_TRUE(m_window.openFile(path).ok());
    {
        // A copy left by a crash, as deep as the file above.
        QFile copy(m_window.autosave()->copyPath());
        ASSERT_TRUE(copy.open(QIODevice::WriteOnly));
        copy.write(QByteArray::fromStdString(deepPlan()));
    }
    MainWindow reopened;
    reopened.autosave()->setDirectory(m_autosaveDir.path());
    reopened.setRecoveryPrompt([](const QString &) { return true; });

    ASSERT_TRUE(reopened.openFile(path).ok());

    EXPECT_TRUE(documentRefuses(*reopened.document()));
}

// Within the limit the studio reads what the CLI reads: a plan of pars nested 10,000
// lists deep opens, checks, prints and is drawn.
TEST_F(DeepNestingTest, APlanAtTheLimitOpensAndIsDrawn) {
    std::string text = "(plan p (params) (seq ";
    std::string close = "))";
    for (int lists = 2; lists + 2 <= 10'000; lists += 2) {
        text += "(par none (seq ";
        close += "))";
    }
    text += "nothing" + close + "\n";
    ASSERT_TRUE(m_window.openFile(m_files.write(QStringLiteral("p.yalta"), text)).ok());

    EXPECT_TRUE(m_window.document()->syntaxOk());
    EXPECT_EQ(m_window.document()->errorCount(), 0) << m_window.document()->firstError();
    EXPECT_NE(m_window.document()->findNode("0.0"), nullptr);
}

} // namespace
} // namespace yalta::editor
