#include "editor/commands/delete_node_command.h"
#include "editor/plan_document.h"
#include "tests/editor/plan_files.h"

#include <QFile>
#include <QSignalSpy>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

std::string contents(const QString &path) {
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    return file.readAll().toStdString();
}

TEST(DocumentSaveTest, SavesTheEditedCanonicalTextAndReopensTheSame) {
    test::PlanFiles files;
    PlanDocument document;
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")).ok());
    document.undoStack()->push(new commands::DeleteNodeCommand(&document, "0.0.2.1"));
    ASSERT_TRUE(document.isModified());
    const QString path = files.path(QStringLiteral("edited.yalta"));
    QSignalSpy changed(&document, &PlanDocument::changed);

    const Status saved = document.save(path);

    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(changed.count(), 1);
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(document.filePath(), path);
    EXPECT_EQ(contents(path), document.text());
    EXPECT_EQ(contents(path).find("(act ActAtom act6)"), std::string::npos); // gone

    PlanDocument reopened;
    ASSERT_TRUE(reopened.load(path).ok());
    EXPECT_EQ(reopened.text(), document.text());

    // Undoing past the save modifies the document again.
    document.undoStack()->undo();
    EXPECT_TRUE(document.isModified());
    ASSERT_TRUE(document.save().ok()); // to its own file now
    EXPECT_NE(contents(path).find("(act ActAtom act6)"), std::string::npos);
}

TEST(DocumentSaveTest, AFailedSaveChangesNothing) {
    PlanDocument document;
    EXPECT_FALSE(document.save().ok()); // no file yet
    ASSERT_TRUE(
        document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/synchronisation.yalta")).ok());
    document.undoStack()->push(new commands::DeleteNodeCommand(&document, "0.0.2.1"));
    const QString before = document.filePath();

    const Status saved = document.save(QStringLiteral("/nonexistent-folder/plan.yalta"));

    ASSERT_FALSE(saved.ok());
    EXPECT_NE(saved.error().find("/nonexistent-folder/plan.yalta"), std::string::npos);
    EXPECT_TRUE(document.isModified());
    EXPECT_EQ(document.filePath(), before);
}

} // namespace
} // namespace yalta::editor
