// Sync graphs (the plan's and a composite class's) and plan-wide rules in the
// Declarations dock: added, edited, renamed and removed as text, each one undoable step;
// what the parser or the namespaces refuse is refused with the reason and changes nothing.

#include "editor/declaration_list_page.h"
#include "editor/declarations_dock.h"
#include "editor/plan_document.h"
#include "tests/editor/plan_files.h"

#include <QComboBox>
#include <QListWidget>
#include <QTabWidget>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

using commands::DeclarationKind;

const std::string kSyncPlan =
    "(class step (kind atomic) (duration 1 3))\n"
    "(class pair (kind composite)\n"
    "  (action p1 step) (action p2 step)\n"
    "  (sync L1 (before p1 p2))\n"
    "  (body (seq (par L1 (seq (act ActAtom p1)) (seq (act ActAtom p2))))))\n"
    "(action a1 step) (action a2 step) (action both pair)\n"
    "(sync G1 (before a1 a2))\n"
    "(rule low (when (< *battery 10)) (then (alarm \"low battery\")))\n"
    "(plan main (params)\n"
    "  (seq (par G1 (seq (act ActAtom a1)) (seq (act ActAtom a2))) (act ActComp both)))\n";

bool has(const std::string &text, const std::string &needle) {
    return text.find(needle) != std::string::npos;
}

class SyncDeclarationsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("syncs.yalta"), kSyncPlan)).ok());
        ASSERT_TRUE(m_document.syntaxOk());
        ASSERT_EQ(m_document.errorCount(), 0) << m_document.text();
    }

    // The page's edit is one command: undo gives back the text before, redo the edit's.
    template<class Edit>
    void step(Edit edit) {
        const std::string before = m_document.text();
        const Status status = edit();
        ASSERT_TRUE(status.ok()) << status.error();
        const std::string edited = m_document.text();
        EXPECT_NE(edited, before);
        m_document.undoStack()->undo();
        EXPECT_EQ(m_document.text(), before);
        m_document.undoStack()->redo();
        EXPECT_EQ(m_document.text(), edited);
    }

    // The edit is refused with that reason, shown on the page, and changes nothing.
    template<class Edit>
    void refused(DeclarationListPage &page, Edit edit, const std::string &reason) {
        const std::string before = m_document.text();
        const int commands = m_document.undoStack()->count();
        const Status status = edit();
        ASSERT_FALSE(status.ok());
        EXPECT_EQ(status.error(), reason);
        EXPECT_EQ(page.message().toStdString(), reason);
        EXPECT_EQ(m_document.text(), before);
        EXPECT_EQ(m_document.undoStack()->count(), commands);
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    DeclarationsDock m_dock{&m_document};
};

TEST_F(SyncDeclarationsTest, TheDockHasATabForSyncGraphsAndOneForRules) {
    auto *tabs = m_dock.findChild<QTabWidget *>();
    ASSERT_NE(tabs, nullptr);
    EXPECT_EQ(tabs->count(), 6);
    DeclarationListPage *syncs = m_dock.showPage(DeclarationKind::Sync);
    ASSERT_NE(syncs, nullptr);
    EXPECT_EQ(tabs->currentWidget(), syncs);
    EXPECT_EQ(syncs->list()->count(), 1);
    EXPECT_EQ(syncs->list()->item(0)->text(), QStringLiteral("(sync G1 (before a1 a2))"));
    // The scopes: the plan and the composite class.
    auto *scopes = syncs->findChild<QComboBox *>(QStringLiteral("scopeCombo"));
    ASSERT_NE(scopes, nullptr);
    EXPECT_EQ(scopes->count(), 2);
    DeclarationListPage *rules = m_dock.showPage(DeclarationKind::Rule);
    ASSERT_NE(rules, nullptr);
    EXPECT_EQ(rules->findChild<QComboBox *>(QStringLiteral("scopeCombo")), nullptr);
    ASSERT_EQ(rules->list()->count(), 1);
    EXPECT_EQ(rules->list()->item(0)->text(),
              QStringLiteral("(rule low (when (< *battery 10)) (then (alarm \"low battery\")))"));
}

TEST_F(SyncDeclarationsTest, APlanSyncGraphIsAddedEditedRenamedAndRemoved) {
    DeclarationListPage &syncs = *m_dock.page(DeclarationKind::Sync);
    step([&] { return syncs.add(QStringLiteral("(sync G2 (with a1 a2))")); });
    EXPECT_TRUE(has(m_document.text(), "(sync G2 (with a1 a2))"));
    EXPECT_EQ(syncs.list()->count(), 2);
    step(
        [&] { return syncs.edit(QStringLiteral("G1"), QStringLiteral("(sync G1 (with a1 a2))")); });
    EXPECT_TRUE(has(m_document.text(), "(sync G1 (with a1 a2))"));

    // Renamed, the par that names it follows.
    step([&] { return syncs.rename(QStringLiteral("G1"), QStringLiteral("G9")); });
    EXPECT_TRUE(has(m_document.text(), "(sync G9 "));
    EXPECT_TRUE(has(m_document.text(), "(par G9 "));
    EXPECT_EQ(m_document.errorCount(), 0) << m_document.text();

    // In use, it stays; unused, it goes.
    refused(
        syncs, [&] { return syncs.remove(QStringLiteral("G9")); }, "'G9' is used by the plan");
    step([&] { return syncs.remove(QStringLiteral("G2")); });
    EXPECT_FALSE(has(m_document.text(), "G2"));
}

TEST_F(SyncDeclarationsTest, AClassLocalSyncGraphLivesInItsClass) {
    DeclarationListPage &syncs = *m_dock.page(DeclarationKind::Sync);
    syncs.setScope(QStringLiteral("pair"));
    EXPECT_EQ(syncs.scope(), QStringLiteral("pair"));
    ASSERT_EQ(syncs.list()->count(), 1);
    EXPECT_EQ(syncs.list()->item(0)->text(), QStringLiteral("(sync L1 (before p1 p2))"));
    step([&] { return syncs.add(QStringLiteral("(sync L2 (with p1 p2))")); });
    const lang::ClassDecl *pair = m_document.program().findClass("pair");
    ASSERT_NE(pair, nullptr);
    ASSERT_EQ(pair->syncs.size(), 2u);
    EXPECT_EQ(pair->syncs[1].name.text, "L2");
    EXPECT_TRUE(m_document.program().syncs.size() == 1); // the plan's are as they were
    step([&] {
        return syncs.edit(QStringLiteral("L2"), QStringLiteral("(sync L2 (before p2 p1))"));
    });
    EXPECT_TRUE(has(m_document.text(), "(sync L2 (before p2 p1))"));
    step([&] { return syncs.rename(QStringLiteral("L1"), QStringLiteral("L5")); });
    EXPECT_TRUE(has(m_document.text(), "(par L5 "));
    refused(
        syncs, [&] { return syncs.remove(QStringLiteral("L5")); },
        "'L5' is used by the body of pair");
    step([&] { return syncs.remove(QStringLiteral("L2")); });
    EXPECT_EQ(m_document.program().findClass("pair")->syncs.size(), 1u);
    // A name of the plan's graphs is free in the class, and the other way round.
    step([&] { return syncs.add(QStringLiteral("(sync G1 (with p1 p2))")); });
}

TEST_F(SyncDeclarationsTest, APlanWideRuleIsAddedEditedRenamedAndRemoved) {
    DeclarationListPage &rules = *m_dock.page(DeclarationKind::Rule);
    step([&] {
        return rules.add(
            QStringLiteral("(rule hot (when (> *temperature 60)) (then (interrupt)))"));
    });
    ASSERT_EQ(m_document.program().rules.size(), 2u);
    EXPECT_EQ(m_document.program().rules[1].name.text, "hot");
    EXPECT_EQ(rules.list()->count(), 2);
    step([&] {
        return rules.edit(
            QStringLiteral("low"),
            QStringLiteral("(rule low (when (< *battery 5)) (then (alarm \"low\")))"));
    });
    EXPECT_TRUE(has(m_document.text(), "(rule low (when (< *battery 5))"));
    step([&] { return rules.rename(QStringLiteral("hot"), QStringLiteral("overheat")); });
    EXPECT_TRUE(has(m_document.text(), "(rule overheat "));
    step([&] { return rules.remove(QStringLiteral("overheat")); });
    EXPECT_EQ(m_document.program().rules.size(), 1u);
}

TEST_F(SyncDeclarationsTest, WhatIsRefusedSaysWhy) {
    DeclarationListPage &syncs = *m_dock.page(DeclarationKind::Sync);
    refused(
        syncs, [&] { return syncs.add(QStringLiteral("(sync G1 (before a2 a1))")); },
        "there is already a sync named 'G1'");
    refused(
        syncs,
        [&] { return syncs.add(QStringLiteral("(rule r (when true) (then (alarm \"x\")))")); },
        "write one (sync ...) form");
    // The parser's message, with its place in the text typed.
    const std::string before = m_document.text();
    const Status broken = syncs.add(QStringLiteral("(sync G3 (before a1"));
    ASSERT_FALSE(broken.ok());
    EXPECT_EQ(broken.error().rfind("1:", 0), 0u) << broken.error();
    EXPECT_EQ(syncs.message().toStdString(), broken.error());
    EXPECT_EQ(m_document.text(), before);
    refused(
        syncs,
        [&] {
            return syncs.edit(QStringLiteral("G1"), QStringLiteral("(sync G7 (before a1 a2))"));
        },
        "the text names another declaration: rename 'G1' with Rename");

    DeclarationListPage &rules = *m_dock.page(DeclarationKind::Rule);
    refused(
        rules,
        [&] { return rules.add(QStringLiteral("(rule low (when true) (then (alarm \"x\")))")); },
        "there is already a rule named 'low'");
    refused(
        rules, [&] { return rules.rename(QStringLiteral("low"), QStringLiteral("a.b")); },
        "'a.b' is no name: a letter or '_', then letters, digits, '_' or '-'");
    EXPECT_EQ(m_document.undoStack()->count(), 0);
}

} // namespace
} // namespace yalta::editor
