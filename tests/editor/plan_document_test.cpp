#include "editor/plan_document.h"
#include "editor/text_view.h"
#include "lang/printer.h"
#include "tests/editor/plan_files.h"

#include <QFontMetricsF>
#include <QSignalSpy>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

using test::kUnknownClassPlan;
using test::kValidPlan;
using test::lineOf;

const lang::Diagnostic *findError(const PlanDocument &document, const std::string &needle) {
    for (const lang::Diagnostic &d : document.diagnostics())
        if (d.severity == lang::Severity::Error && d.message.find(needle) != std::string::npos)
            return &d;
    return nullptr;
}

TEST(PlanDocumentTest, StartsEmpty) {
    PlanDocument document;
    EXPECT_TRUE(document.filePath().isEmpty());
    EXPECT_EQ(document.displayName(), QStringLiteral("untitled"));
    EXPECT_TRUE(document.text().empty());
    EXPECT_TRUE(document.diagnostics().empty());
}

TEST(PlanDocumentTest, LoadsAValidPlanWithoutDiagnostics) {
    test::PlanFiles files;
    const QString path = files.write(QStringLiteral("valid.yalta"), kValidPlan);
    PlanDocument document;
    QSignalSpy changed(&document, &PlanDocument::changed);

    const Status loaded = document.load(path);

    ASSERT_TRUE(loaded.ok()) << loaded.error();
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(document.displayName(), QStringLiteral("valid.yalta"));
    EXPECT_EQ(document.fileText(), kValidPlan);
    EXPECT_TRUE(document.syntaxOk());
    EXPECT_TRUE(document.diagnostics().empty())
        << lang::formatDiagnostic("valid.yalta", document.diagnostics().front());
    EXPECT_EQ(document.errorCount(), 0);
    EXPECT_EQ(document.warningCount(), 0);
    ASSERT_EQ(document.program().classes.size(), 1u);
    ASSERT_EQ(document.program().actions.size(), 1u);
    ASSERT_TRUE(document.program().plan.has_value());
    EXPECT_NE(document.program().findClass("step"), nullptr);
    EXPECT_NE(document.program().findAction("act1"), nullptr);
    EXPECT_EQ(document.text(), lang::print(document.program()));
}

TEST(PlanDocumentTest, TextViewShowsTheCanonicalText) {
    test::PlanFiles files;
    PlanDocument document;
    TextView view(&document);
    ASSERT_TRUE(document.load(files.write(QStringLiteral("valid.yalta"), kValidPlan)).ok());

    EXPECT_EQ(view.toPlainText(), QString::fromStdString(lang::print(document.program())));
    EXPECT_FALSE(view.hasUnappliedEdits()); // loading is no edit of the text
    // Every glyph as wide as the next (QFontInfo::fixedPitch() is false for some monospace
    // fonts, Noto Sans Mono among them).
    const QFontMetricsF metrics(view.font());
    EXPECT_EQ(metrics.horizontalAdvance(QLatin1Char('i')),
              metrics.horizontalAdvance(QLatin1Char('W')));
}

TEST(PlanDocumentTest, UnknownClassIsAnErrorAtItsLineOfTheShownText) {
    test::PlanFiles files;
    PlanDocument document;
    ASSERT_TRUE(document.load(files.write(QStringLiteral("bad.yalta"), kUnknownClassPlan)).ok());

    EXPECT_TRUE(document.syntaxOk()); // a check error: the program is complete
    EXPECT_GE(document.errorCount(), 1);
    const lang::Diagnostic *error = findError(document, "nosuch");
    ASSERT_NE(error, nullptr);
    const int expectedLine = lineOf(document.text(), "(action act1 nosuch)");
    ASSERT_GT(expectedLine, 0) << document.text();
    EXPECT_EQ(error->pos.line, expectedLine);
    EXPECT_GE(error->pos.column, 1);
}

TEST(PlanDocumentTest, SyntaxErrorKeepsTheFileTextAndItsPlaces) {
    const std::string broken = "(class step (kind atomic) (duration 1 3))\n"
                               "(action act1 step\n";
    test::PlanFiles files;
    PlanDocument document;
    TextView view(&document);
    ASSERT_TRUE(document.load(files.write(QStringLiteral("broken.yalta"), broken)).ok());

    EXPECT_FALSE(document.syntaxOk());
    EXPECT_EQ(document.text(), broken);
    EXPECT_EQ(view.toPlainText(), QString::fromStdString(broken));
    ASSERT_GE(document.errorCount(), 1);
    for (const lang::Diagnostic &d : document.diagnostics())
        EXPECT_LE(d.pos.line, 3) << d.message; // within the file (or at its end)
}

TEST(PlanDocumentTest, AFailedLoadLeavesTheDocumentAsItWas) {
    test::PlanFiles files;
    PlanDocument document;
    ASSERT_TRUE(document.load(files.write(QStringLiteral("valid.yalta"), kValidPlan)).ok());
    const std::string textBefore = document.text();
    QSignalSpy changed(&document, &PlanDocument::changed);

    const Status loaded = document.load(files.path(QStringLiteral("missing.yalta")));

    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.error().find("missing.yalta"), std::string::npos) << loaded.error();
    EXPECT_EQ(changed.count(), 0);
    EXPECT_EQ(document.displayName(), QStringLiteral("valid.yalta"));
    EXPECT_EQ(document.text(), textBefore);
}

} // namespace
} // namespace yalta::editor
