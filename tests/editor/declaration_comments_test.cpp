// Comments survive the declaration edits of the panels: an edit typed without comments
// keeps the declaration's, one typed with comments has those, and undo restores the text
// exactly. The class library's fields keep their clauses' comments, also when a clause
// is cleared.

#include "editor/class_library_dock.h"
#include "editor/commands/declaration_ref.h"
#include "editor/commands/replace_declaration_command.h"
#include "editor/declaration_list_page.h"
#include "editor/declaration_text.h"
#include "editor/plan_document.h"
#include "tests/editor/plan_files.h"

#include <QListWidget>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

using commands::DeclarationKind;

const std::string kCommentedPlan = "; the arm holds an object\n"
                                   "(relation holds 2)\n"
                                   "; the operator says go\n"
                                   "(event go \"start\")\n"
                                   "; the arm is free\n"
                                   "(condition free_arm (not (holds \"bras1\" \"male\")))\n"
                                   "; one step of the arm\n"
                                   "(class step (kind atomic)\n"
                                   "  ; one to three seconds\n"
                                   "  (duration 1 3)\n"
                                   "  ; never while holding\n"
                                   "  (pre (not (holds \"bras1\" \"male\")))\n"
                                   "  ; watch the grip\n"
                                   "  (rule grip (when (holds \"bras1\" \"male\")) (then (alarm "
                                   "\"held\")))\n"
                                   "  ; the end of step\n"
                                   "  )\n"
                                   "; the only step\n"
                                   "(action a1 step)\n"
                                   "(plan p (params)\n"
                                   "  (seq (react go) (cond (condition free_arm) (seq (act "
                                   "ActAtom a1)))))\n";

bool has(const std::string &text, const std::string &needle) {
    return text.find(needle) != std::string::npos;
}

class DeclarationCommentsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_document.load(m_files.write(QStringLiteral("commented.yalta"), kCommentedPlan)).ok());
        ASSERT_TRUE(m_document.syntaxOk());
        m_original = m_document.text();
        for (const char *comment :
             {"; the arm holds an object", "; the operator says go", "; the arm is free",
              "; one step of the arm", "; one to three seconds", "; never while holding",
              "; watch the grip", "; the end of step", "; the only step"})
            ASSERT_TRUE(has(m_original, comment)) << comment << " in\n" << m_original;
    }

    // After an edit: undo gives back the text before it exactly, redo the edit's text.
    void undoRedo(const std::string &before) {
        const std::string edited = m_document.text();
        EXPECT_NE(edited, before);
        m_document.undoStack()->undo();
        EXPECT_EQ(m_document.text(), before);
        m_document.undoStack()->redo();
        EXPECT_EQ(m_document.text(), edited);
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    std::string m_original;
};

TEST_F(DeclarationCommentsTest, EditsTypedWithoutCommentsKeepTheDeclarationsComments) {
    DeclarationListPage conditions(&m_document, DeclarationKind::Condition);
    ASSERT_TRUE(conditions
                    .edit(QStringLiteral("free_arm"),
                          QStringLiteral("(condition free_arm (holds \"bras1\" \"femelle\"))"))
                    .ok());
    std::string text = m_document.text();
    EXPECT_TRUE(has(text, "; the arm is free\n(condition free_arm (holds \"bras1\" \"femelle\"))"))
        << text;
    undoRedo(m_original);

    DeclarationListPage events(&m_document, DeclarationKind::Event);
    std::string before = m_document.text();
    ASSERT_TRUE(events.edit(QStringLiteral("go"), QStringLiteral("(event go \"begin\")")).ok());
    EXPECT_TRUE(has(m_document.text(), "; the operator says go\n(event go \"begin\")"));
    undoRedo(before);

    DeclarationListPage relations(&m_document, DeclarationKind::Relation);
    before = m_document.text();
    ASSERT_TRUE(relations.edit(QStringLiteral("holds"), QStringLiteral("(relation holds 3)")).ok());
    EXPECT_TRUE(has(m_document.text(), "; the arm holds an object\n(relation holds 3)"));
    undoRedo(before);

    DeclarationListPage instances(&m_document, DeclarationKind::Instance);
    before = m_document.text();
    ASSERT_TRUE(
        instances.edit(QStringLiteral("a1"), QStringLiteral("(action a1 step (mode \"semi\"))"))
            .ok());
    EXPECT_TRUE(has(m_document.text(), "; the only step\n(action a1 step (mode \"semi\"))"));
    undoRedo(before);

    // The whole history undone: the file's text again, every comment in it.
    while (m_document.undoStack()->canUndo())
        m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), m_original);
}

TEST_F(DeclarationCommentsTest, CommentsTypedWithTheEditReplaceTheOldOnes) {
    DeclarationListPage conditions(&m_document, DeclarationKind::Condition);
    ASSERT_TRUE(conditions
                    .edit(QStringLiteral("free_arm"),
                          QStringLiteral("; typed above\n(condition free_arm (holds \"a\" \"b\"))"))
                    .ok());
    EXPECT_TRUE(has(m_document.text(), "; typed above\n(condition free_arm"));
    EXPECT_FALSE(has(m_document.text(), "; the arm is free"));
    undoRedo(m_original);

    // A comment after the form, on its line, goes above it with the declaration.
    DeclarationListPage events(&m_document, DeclarationKind::Event);
    const std::string before = m_document.text();
    ASSERT_TRUE(
        events.edit(QStringLiteral("go"), QStringLiteral("(event go \"x\") ; typed after")).ok());
    EXPECT_TRUE(has(m_document.text(), "; typed after\n(event go \"x\")")) << m_document.text();
    EXPECT_FALSE(has(m_document.text(), "; the operator says go"));
    undoRedo(before);
}

TEST_F(DeclarationCommentsTest, ListRowsShowTheDeclarationAndTheirTooltipsItsComments) {
    DeclarationListPage conditions(&m_document, DeclarationKind::Condition);
    ASSERT_EQ(conditions.list()->count(), 1);
    EXPECT_EQ(conditions.list()->item(0)->text(),
              QStringLiteral("(condition free_arm (not (holds \"bras1\" \"male\")))"));
    EXPECT_TRUE(
        conditions.list()->item(0)->toolTip().startsWith(QStringLiteral("; the arm is free")));
}

TEST_F(DeclarationCommentsTest, AClassReplacedByATextWithoutCommentsKeepsThemAll) {
    Result<lang::Program> fragment = parseDeclaration(
        DeclarationKind::Class,
        "(class step (kind atomic) (duration 1 5) (pre (not (holds \"bras1\" \"male\")))"
        " (rule grip (when (holds \"bras1\" \"femelle\")) (then (alarm \"held\"))))");
    ASSERT_TRUE(fragment.ok()) << fragment.error();
    m_document.undoStack()->push(new commands::ReplaceDeclarationCommand(
        &m_document, {DeclarationKind::Class, {}, "step"}, std::move(fragment).value()));
    ASSERT_EQ(m_document.undoStack()->count(), 1);
    const std::string text = m_document.text();
    EXPECT_TRUE(has(text, "(duration 1 5)")) << text;
    EXPECT_TRUE(has(text, "\"femelle\""));
    for (const char *comment : {"; one step of the arm", "; one to three seconds",
                                "; never while holding", "; watch the grip", "; the end of step"})
        EXPECT_TRUE(has(text, comment)) << comment << " in\n" << text;
    undoRedo(m_original);
}

TEST_F(DeclarationCommentsTest, ClassFieldsKeepTheirClausesComments) {
    ClassLibraryDock library(&m_document);
    ASSERT_TRUE(
        library.setField(QStringLiteral("step"), ClassField::Duration, QStringLiteral("2 4")).ok());
    EXPECT_TRUE(has(m_document.text(), "; one to three seconds\n  (duration 2 4)"))
        << m_document.text();
    undoRedo(m_original);

    // A rule rewritten under its name keeps the comment above it.
    std::string before = m_document.text();
    ASSERT_TRUE(library
                    .setField(QStringLiteral("step"), ClassField::Rules,
                              QStringLiteral("(rule grip (when (holds \"bras1\" \"x\")) (then "
                                             "(alarm \"held\")))"))
                    .ok());
    EXPECT_TRUE(
        has(m_document.text(), "; watch the grip\n  (rule grip (when (holds \"bras1\" \"x\"))"))
        << m_document.text();
    undoRedo(before);

    // A comment typed in the field replaces the clause's.
    before = m_document.text();
    ASSERT_TRUE(library
                    .setField(QStringLiteral("step"), ClassField::Pre,
                              QStringLiteral("(holds \"bras1\" \"femelle\") ; typed"))
                    .ok())
        << library.message().toStdString();
    EXPECT_TRUE(has(m_document.text(), "; typed\n  (pre (holds \"bras1\" \"femelle\"))"))
        << m_document.text();
    EXPECT_FALSE(has(m_document.text(), "; never while holding"));
    undoRedo(before);

    // A cleared clause is gone, its comments stay in the class.
    before = m_document.text();
    ASSERT_TRUE(library.setField(QStringLiteral("step"), ClassField::Duration, QString()).ok());
    const std::string text = m_document.text();
    EXPECT_TRUE(m_document.syntaxOk()) << text;
    EXPECT_FALSE(has(text, "(duration"));
    EXPECT_TRUE(has(text, "; one to three seconds")) << text;
    undoRedo(before);
}

} // namespace
} // namespace yalta::editor
