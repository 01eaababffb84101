#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/set_node_name_command.h"
#include "editor/diagnostics_dock.h"
#include "editor/plan_document.h"
#include "tests/editor/plan_files.h"

#include <QListWidget>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

QString expectedRow(const lang::Diagnostic &d) {
    return QStringLiteral("%1:%2: %3: %4")
        .arg(d.pos.line)
        .arg(d.pos.column)
        .arg(QString::fromLatin1(d.severity == lang::Severity::Error ? "error" : "warning"),
             QString::fromStdString(d.message));
}

int errorRow(const PlanDocument &document, const std::string &needle) {
    const lang::Diagnostics &all = document.diagnostics();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].severity == lang::Severity::Error
            && all[i].message.find(needle) != std::string::npos)
            return static_cast<int>(i);
    return -1;
}

// issue 18: 200 KB of garbage gave 86,971 rows; the first hundred say what is wrong.
TEST(DiagnosticsDockTest, ShowsTheFirstHundredAndHowManyMore) {
    test::PlanFiles files;
    PlanDocument document;
    DiagnosticsDock dock(&document);
    auto *list = dock.findChild<QListWidget *>();
    ASSERT_NE(list, nullptr);
    std::string garbage;
    for (int i = 0; i < 300; ++i)
        garbage += "(relation r" + std::to_string(i) + " x)\n"; // each arity is no number
    ASSERT_TRUE(document.load(files.write(QStringLiteral("junk.yalta"), garbage)).ok());
    const std::size_t all = document.diagnostics().size();
    ASSERT_GT(all, DiagnosticsDock::kShownDiagnostics);

    ASSERT_EQ(list->count(), static_cast<int>(DiagnosticsDock::kShownDiagnostics) + 1);
    EXPECT_EQ(list->item(0)->text(), expectedRow(document.diagnostics().front()));
    const QString last = list->item(list->count() - 1)->text();
    EXPECT_TRUE(last.contains(QString::number(all - DiagnosticsDock::kShownDiagnostics)))
        << last.toStdString();
    EXPECT_TRUE(last.contains(QStringLiteral("more")));
}

TEST(DiagnosticsDockTest, ListsEveryDiagnosticInOrder) {
    test::PlanFiles files;
    PlanDocument document;
    DiagnosticsDock dock(&document);
    auto *list = dock.findChild<QListWidget *>();
    ASSERT_NE(list, nullptr);
    EXPECT_EQ(list->count(), 0);

    ASSERT_TRUE(
        document.load(files.write(QStringLiteral("bad.yalta"), test::kUnknownClassPlan)).ok());

    const lang::Diagnostics &all = document.diagnostics();
    ASSERT_EQ(list->count(), static_cast<int>(all.size()));
    for (int row = 0; row < list->count(); ++row)
        EXPECT_EQ(list->item(row)->text(), expectedRow(all[static_cast<std::size_t>(row)]));
    const int row = errorRow(document, "nosuch");
    ASSERT_GE(row, 0);
    EXPECT_TRUE(list->item(row)->text().contains(QStringLiteral(": error: ")));
    EXPECT_TRUE(list->item(row)->toolTip().startsWith(QStringLiteral("bad.yalta:")));

    ASSERT_TRUE(document.load(files.write(QStringLiteral("ok.yalta"), test::kValidPlan)).ok());
    EXPECT_EQ(list->count(), 0);
}

TEST(DiagnosticsDockTest, ClickingARowEmitsItsPlace) {
    test::PlanFiles files;
    PlanDocument document;
    DiagnosticsDock dock(&document);
    ASSERT_TRUE(
        document.load(files.write(QStringLiteral("bad.yalta"), test::kUnknownClassPlan)).ok());
    dock.resize(600, 200);
    dock.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dock));
    auto *list = dock.findChild<QListWidget *>();
    const int row = errorRow(document, "nosuch");
    ASSERT_GE(row, 0);
    const lang::Diagnostic &error = document.diagnostics()[static_cast<std::size_t>(row)];
    QSignalSpy activated(&dock, &DiagnosticsDock::diagnosticActivated);

    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(row)).center());

    ASSERT_EQ(activated.count(), 1);
    EXPECT_EQ(activated.at(0).at(0).toInt(), error.pos.line);
    EXPECT_EQ(activated.at(0).at(1).toInt(), error.pos.column);
}

// Issue 15: after an edit only the rows of the diagnostics that changed are made anew; an
// edit that changes none leaves every row as it was.
TEST(DiagnosticsDockTest, AnEditKeepsTheRowsOfTheDiagnosticsItLeavesAsTheyWere) {
    test::PlanFiles files;
    PlanDocument document;
    DiagnosticsDock dock(&document);
    auto *list = dock.findChild<QListWidget *>();
    ASSERT_NE(list, nullptr);
    const std::string plan = "(class step (kind atomic))\n"
                             "(action a step) (action b step) (action x nosuch)\n"
                             "(plan p (params) (seq (act ActAtom a) (act ActAtom b)))\n";
    ASSERT_TRUE(document.load(files.write(QStringLiteral("one.yalta"), plan)).ok());
    ASSERT_TRUE(document.syntaxOk());
    const int before = list->count();
    ASSERT_GT(before, 0);
    std::vector<QListWidgetItem *> rows;
    for (int i = 0; i < before; ++i)
        rows.push_back(list->item(i));

    // A placeholder after b's act: the same diagnostics, the same rows.
    document.undoStack()->push(new commands::InsertNodesCommand(&document, "0", 2, {lang::Node{}}));
    ASSERT_NE(document.findNode("0.2"), nullptr);
    ASSERT_EQ(list->count(), before);
    for (int i = 0; i < before; ++i)
        EXPECT_EQ(list->item(i), rows[static_cast<std::size_t>(i)]) << i;

    // b's act runs an undeclared instance: b is unused now, and ghost unknown; the
    // diagnostics that stay keep their rows.
    document.undoStack()->push(new commands::SetNodeNameCommand(&document, "0.1", "ghost"));
    ASSERT_EQ(static_cast<std::size_t>(list->count()), document.diagnostics().size());
    ASSERT_GT(list->count(), before);
    int kept = 0;
    for (int i = 0; i < list->count(); ++i) {
        EXPECT_EQ(list->item(i)->text(), expectedRow(document.diagnostics()[i])) << i;
        kept += std::count(rows.begin(), rows.end(), list->item(i)) > 0 ? 1 : 0;
    }
    EXPECT_EQ(kept, before);
    document.undoStack()->undo();
    ASSERT_EQ(list->count(), before);
    for (int i = 0; i < before; ++i)
        EXPECT_EQ(list->item(i), rows[static_cast<std::size_t>(i)]) << i;
}

} // namespace
} // namespace yalta::editor
