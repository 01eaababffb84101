// The class library, the declarations dock and the class-body tabs, driven as the user
// drives them: what they refuse, with the reason, changes nothing.

#include "app/studio/main_window.h"
#include "editor/class_body_view.h"
#include "editor/class_library_dock.h"
#include "editor/commands/delete_node_command.h"
#include "editor/declaration_list_page.h"
#include "editor/declarations_dock.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/diagram_tabs.h"
#include "editor/edit_actions.h"
#include "editor/plan_document.h"

#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QListWidget>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

using commands::DeclarationKind;

int nodeCount(const lang::Node &node) {
    int count = 1;
    for (const lang::Node &child : node.children)
        count += nodeCount(child);
    return count;
}

class DeclarationPanelsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(
            m_window.openFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta")).ok());
        m_window.resize(1400, 900);
        m_window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_window));
    }
    PlanDocument &document() { return *m_window.document(); }

    studio::MainWindow m_window;
};

TEST_F(DeclarationPanelsTest, TheClassLibraryListsAndEditsClasses) {
    ClassLibraryDock &library = *m_window.classLibraryDock();
    EXPECT_EQ(library.classList()->count(), 7);
    library.selectClass(QStringLiteral("aller"));
    EXPECT_EQ(library.fieldEdit(ClassField::Duration)->text(), QStringLiteral("0.5 20"));
    EXPECT_EQ(library.kindCombo()->currentText(), QStringLiteral("atomic"));

    // Typed into the field, as the user does: one command, the text follows.
    QLineEdit *duration = library.fieldEdit(ClassField::Duration);
    duration->setFocus();
    duration->selectAll();
    QTest::keyClicks(duration, QStringLiteral("2 30"));
    QTest::keyClick(duration, Qt::Key_Return);
    EXPECT_EQ(document().undoStack()->count(), 1);
    EXPECT_NE(document().text().find("(duration 2 30)"), std::string::npos);
    EXPECT_TRUE(library.message().isEmpty());

    // A bad expression: the parser's message, no edit.
    const std::string before = document().text();
    EXPECT_FALSE(
        library.setField(QStringLiteral("aller"), ClassField::Pre, QStringLiteral("(not")).ok());
    EXPECT_FALSE(library.message().isEmpty());
    EXPECT_EQ(document().text(), before);
    EXPECT_EQ(document().undoStack()->count(), 1);

    // A used class cannot go, and says which action uses it.
    EXPECT_FALSE(library.removeClass(QStringLiteral("prendre")).ok());
    EXPECT_EQ(
        library.message(),
        QStringLiteral("'prendre' is used by the action prendre_objet of the class chercher"));

    // A new class, its kind, then away again.
    ASSERT_TRUE(library.createClass(QStringLiteral("lacher"), lang::ClassKind::Atomic).ok());
    EXPECT_EQ(library.classList()->count(), 8);
    EXPECT_EQ(library.selectedClass(), QStringLiteral("lacher"));
    ASSERT_TRUE(
        library.setField(QStringLiteral("lacher"), ClassField::Kind, QStringLiteral("continuous"))
            .ok());
    EXPECT_NE(document().text().find("(class lacher (kind continuous))"), std::string::npos);
    EXPECT_TRUE(library.removeClass(QStringLiteral("lacher")).ok());
    EXPECT_EQ(library.classList()->count(), 7);
    EXPECT_FALSE(library.createClass(QStringLiteral("aller"), lang::ClassKind::Atomic).ok());
}

TEST_F(DeclarationPanelsTest, TheDeclarationsDockRefusesRemovingWhatIsUsed) {
    DeclarationsDock &dock = *m_window.declarationsDock();
    DeclarationListPage &relations = *dock.showPage(DeclarationKind::Relation);
    EXPECT_EQ(relations.list()->count(), 9);
    EXPECT_FALSE(relations.remove(QStringLiteral("holds")).ok());
    EXPECT_EQ(relations.message(), QStringLiteral("'holds' is used by the class prendre"));

    DeclarationListPage &conditions = *dock.showPage(DeclarationKind::Condition);
    EXPECT_EQ(conditions.list()->count(), 0);
    ASSERT_TRUE(conditions.add(QStringLiteral("(condition tenu (held \"male\"))")).ok());
    EXPECT_EQ(conditions.list()->count(), 1);
    EXPECT_EQ(conditions.list()->item(0)->text(),
              QStringLiteral("(condition tenu (held \"male\"))"));
    // The checker sees it at once: declared and not used.
    bool unused = false;
    for (const lang::Diagnostic &d : document().diagnostics())
        unused = unused || d.message.find("tenu") != std::string::npos;
    EXPECT_TRUE(unused);
    EXPECT_FALSE(conditions.add(QStringLiteral("(condition broken (held")).ok());
    EXPECT_FALSE(conditions.message().isEmpty());
    EXPECT_FALSE(
        conditions.edit(QStringLiteral("tenu"), QStringLiteral("(condition autre T)")).ok());
    ASSERT_TRUE(conditions.rename(QStringLiteral("tenu"), QStringLiteral("saisi")).ok());
    ASSERT_TRUE(conditions.remove(QStringLiteral("saisi")).ok());
    EXPECT_EQ(conditions.list()->count(), 0);

    DeclarationListPage &instances = *dock.showPage(DeclarationKind::Instance);
    EXPECT_EQ(instances.list()->count(), 3);
    instances.setScope(QStringLiteral("chercher"));
    EXPECT_EQ(instances.scope(), QStringLiteral("chercher"));
    EXPECT_EQ(instances.list()->count(), 3);
    EXPECT_FALSE(instances.remove(QStringLiteral("aller_objet")).ok());
    EXPECT_EQ(instances.message(), QStringLiteral("'aller_objet' is used by the body of chercher"));
}

TEST_F(DeclarationPanelsTest, DoubleClickingACompositeActionOpensItsBody) {
    DiagramTabs &tabs = *m_window.diagramTabs();
    EXPECT_EQ(tabs.count(), 1);
    diagram::DiagramView &view = *m_window.diagramPane()->view();
    // 0.0.0.0: chercher_male, in the par's first branch.
    diagram::NodeItem *item = m_window.diagramPane()->scene()->nodeItem("0.0.0.0");
    ASSERT_NE(item, nullptr);
    view.ensureVisible(item);
    const QPoint at = view.mapFromScene(item->sceneBoundingRect().center());
    QTest::mouseDClick(view.viewport(), Qt::LeftButton, {}, at);

    ASSERT_EQ(tabs.count(), 2);
    ClassBodyView *body = tabs.classTab(QStringLiteral("chercher"));
    ASSERT_NE(body, nullptr);
    EXPECT_EQ(tabs.currentWidget(), body);
    // The program is read again after each edit: count now, not through a reference.
    const int bodyNodes = nodeCount(*document().program().findClass("chercher")->body);
    EXPECT_EQ(bodyNodes, 4); // the seq and its three acts
    EXPECT_EQ(static_cast<int>(body->scene()->nodeItems().size()), bodyNodes);
    ASSERT_NE(body->scene()->nodeItem("chercher:0.1"), nullptr);

    // Opened again it is raised, not doubled; the library opens the other one.
    tabs.setCurrentIndex(0);
    EXPECT_EQ(tabs.openClass(QStringLiteral("chercher")), body);
    EXPECT_EQ(tabs.count(), 2);
    m_window.classLibraryDock()->selectClass(QStringLiteral("assembler"));
    emit m_window.classLibraryDock()->bodyRequested(QStringLiteral("assembler"));
    EXPECT_EQ(tabs.count(), 3);
    EXPECT_EQ(tabs.openClass(QStringLiteral("aller")), nullptr); // atomic: no body

    // An edit in the document shows in the open tab; closing the tab loses nothing.
    document().undoStack()->push(new commands::DeleteNodeCommand(&document(), "chercher:0.2"));
    EXPECT_EQ(static_cast<int>(body->scene()->nodeItems().size()), bodyNodes - 1);
    // Delete in the tab removes the selected body node: the edit actions follow the tab.
    tabs.setCurrentWidget(body);
    body->scene()->selectIds({"chercher:0.0"});
    ASSERT_TRUE(m_window.editActions()->deleteAction()->isEnabled());
    m_window.editActions()->deleteAction()->trigger();
    EXPECT_EQ(document().text().find("(act ActAtom aller_objet)"), std::string::npos);
    EXPECT_EQ(static_cast<int>(body->scene()->nodeItems().size()), bodyNodes - 2);
    emit tabs.tabCloseRequested(tabs.indexOf(body));
    EXPECT_EQ(tabs.count(), 2);
    EXPECT_EQ(document().text().find("(act ActAtom aller_retour)"), std::string::npos);
    EXPECT_NE(document().text().find("(body (seq (act ActAtom prendre_objet)))"),
              std::string::npos);
}

} // namespace
} // namespace yalta::editor

namespace yalta::editor {
namespace {

// Issue 15, item 4: an edit of the plan's term changes no declaration, so the
// declarations' lists and the class library keep their items (not rebuilt).
TEST_F(DeclarationPanelsTest, AnEditOfThePlansTermLeavesTheDeclarationListsUntouched) {
    DeclarationListPage &instances = *m_window.declarationsDock()->showPage(
        DeclarationKind::Instance);
    ClassLibraryDock &library = *m_window.classLibraryDock();
    ASSERT_GT(instances.list()->count(), 0);
    ASSERT_GT(library.classList()->count(), 0);
    const QListWidgetItem *firstInstance = instances.list()->item(0);
    const QListWidgetItem *firstClass = library.classList()->item(0);
    const int instanceRows = instances.list()->count();

    const int nodesBefore = nodeCount(document().program().plan->body);
    document().undoStack()->push(new commands::DeleteNodeCommand(&document(), "0.1"));
    ASSERT_LT(nodeCount(document().program().plan->body), nodesBefore);
    EXPECT_EQ(instances.list()->item(0), firstInstance);
    EXPECT_EQ(library.classList()->item(0), firstClass);
    EXPECT_EQ(instances.list()->count(), instanceRows);
    document().undoStack()->undo();
    EXPECT_EQ(instances.list()->item(0), firstInstance);
    EXPECT_EQ(library.classList()->item(0), firstClass);
}

} // namespace
} // namespace yalta::editor
