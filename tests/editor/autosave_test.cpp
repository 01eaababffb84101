#include "app/studio/main_window.h"
#include "editor/autosave.h"
#include "editor/commands/delete_node_command.h"
#include "editor/plan_document.h"
#include "tests/editor/plan_files.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <gtest/gtest.h>
#include <memory>

namespace yalta::editor {
namespace {

using studio::MainWindow;

std::string readAll(const QString &path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().toStdString();
}

// Each test has its own autosave folder and a short interval, so that it waits for the
// autosave timer (a signal, not a sleep) without touching anyone's copies.
class AutosaveTest : public ::testing::Test {
protected:
    std::unique_ptr<MainWindow> makeWindow(bool answer) {
        auto window = std::make_unique<MainWindow>();
        window->autosave()->setDirectory(m_autosaveDir.path());
        window->autosave()->setInterval(10);
        window->setRecoveryPrompt([this, answer](const QString &name) {
            m_asked.append(name);
            return answer;
        });
        return window;
    }

    // Deletes the plan's first instruction and waits for the autosave copy.
    static std::string editAndAutosave(MainWindow &window) {
        PlanDocument *document = window.document();
        QSignalSpy written(window.autosave(), &Autosave::written);
        document->undoStack()->push(new commands::DeleteNodeCommand(document, "0.0"));
        EXPECT_TRUE(document->isModified());
        EXPECT_TRUE(written.wait(5000));
        return document->text();
    }

    test::PlanFiles m_files;
    QTemporaryDir m_autosaveDir;
    QStringList m_asked;
};

TEST_F(AutosaveTest, AnEditIsCopiedAfterTheIntervalAndTheCopyGoesOnSave) {
    auto window = makeWindow(true);
    const QString path = m_files.write(QStringLiteral("plan.yalta"), test::kValidPlan);
    ASSERT_TRUE(window->openFile(path).ok());
    const QString copy = window->autosave()->copyPath();
    EXPECT_TRUE(copy.startsWith(m_autosaveDir.path()));
    EXPECT_FALSE(QFile::exists(copy)); // opening is no edit

    const std::string edited = editAndAutosave(*window);

    EXPECT_EQ(readAll(copy), edited);
    EXPECT_EQ(readAll(path), test::kValidPlan); // the file itself is untouched

    ASSERT_TRUE(window->document()->save().ok());
    EXPECT_FALSE(QFile::exists(copy));
}

TEST_F(AutosaveTest, ACopyLeftByACrashIsRecoveredIntoTheReopenedFile) {
    const QString path = m_files.write(QStringLiteral("plan.yalta"), test::kValidPlan);
    std::string edited;
    {
        auto crashed = makeWindow(true);
        ASSERT_TRUE(crashed->openFile(path).ok());
        edited = editAndAutosave(*crashed);
    } // destroyed without a clean close, as in a crash

    auto window = makeWindow(true);
    ASSERT_TRUE(window->openFile(path).ok());

    EXPECT_EQ(m_asked, QStringList{QStringLiteral("plan.yalta")});
    EXPECT_EQ(window->document()->text(), edited);
    EXPECT_TRUE(window->document()->isModified()); // recovered, not saved yet
    EXPECT_EQ(readAll(path), test::kValidPlan);
    // The recovery is an edit like the others: undo gives the file's text back.
    window->document()->undoStack()->undo();
    EXPECT_NE(window->document()->text(), edited);
    EXPECT_EQ(window->document()->findNode("0.0")->kind, lang::NodeKind::Act);
}

TEST_F(AutosaveTest, DecliningKeepsTheFileTextAndDropsTheCopy) {
    const QString path = m_files.write(QStringLiteral("plan.yalta"), test::kValidPlan);
    QString copy;
    {
        auto crashed = makeWindow(true);
        ASSERT_TRUE(crashed->openFile(path).ok());
        editAndAutosave(*crashed);
        copy = crashed->autosave()->copyPath();
    }
    ASSERT_TRUE(QFile::exists(copy));

    auto window = makeWindow(false);
    ASSERT_TRUE(window->openFile(path).ok());

    EXPECT_EQ(m_asked.size(), 1);
    EXPECT_FALSE(window->document()->isModified());
    EXPECT_EQ(window->document()->findNode("0.0")->kind, lang::NodeKind::Act);
    EXPECT_FALSE(QFile::exists(copy));

    // Nothing is offered a second time.
    auto again = makeWindow(true);
    ASSERT_TRUE(again->openFile(path).ok());
    EXPECT_EQ(m_asked.size(), 1);
}

TEST_F(AutosaveTest, UndoingBackToTheSavedStateDropsTheCopy) {
    const QString path = m_files.write(QStringLiteral("plan.yalta"), test::kValidPlan);
    auto window = makeWindow(true);
    ASSERT_TRUE(window->openFile(path).ok());
    editAndAutosave(*window);
    const QString copy = window->autosave()->copyPath();
    ASSERT_TRUE(QFile::exists(copy));

    window->document()->undoStack()->undo();
    EXPECT_FALSE(QFile::exists(copy));
}

TEST_F(AutosaveTest, AnUntitledPlansCopyIsOfferedAtTheNextStart) {
    std::string edited;
    {
        auto crashed = makeWindow(true);
        ASSERT_TRUE(crashed->document()->filePath().isEmpty());
        // Any change of the text will do: the timer's part is tested above.
        const std::string text = "(event door \"the door opens\")\n"
                                 "(plan main (params) (seq (react door)))\n";
        crashed->document()->replaceText(text);
        ASSERT_TRUE(crashed->autosave()->writeNow());
        edited = crashed->document()->text();
        EXPECT_TRUE(crashed->autosave()->copyPath().endsWith(QStringLiteral("untitled.yalta")));
    }

    auto window = makeWindow(true);
    EXPECT_TRUE(window->recoverAutosave());

    EXPECT_EQ(m_asked, QStringList{QStringLiteral("untitled")});
    EXPECT_EQ(window->document()->text(), edited);
}

TEST_F(AutosaveTest, AnUnwritableFolderIsReportedNotFatal) {
    auto window = makeWindow(true);
    const QString file = m_files.write(QStringLiteral("blocker"), "not a folder");
    window->autosave()->setDirectory(file + QStringLiteral("/autosave"));
    QString error;

    EXPECT_FALSE(window->autosave()->writeNow(&error));

    EXPECT_FALSE(error.isEmpty());
}

} // namespace
} // namespace yalta::editor
