#include "app/studio/main_window.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/edit_actions.h"
#include "editor/plan_document.h"
#include "editor/plan_snippet.h"
#include "editor/text_view.h"
#include "lang/printer.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

class EditActionsTest : public ::testing::Test {
protected:
    void open(const QString &example) {
        ASSERT_TRUE(m_window.openFile(QStringLiteral(YALTA_SOURCE_DIR "/plans/") + example).ok());
    }
    diagram::DiagramScene &scene() { return *m_window.diagramPane()->scene(); }
    PlanDocument &document() { return *m_window.document(); }
    EditActions &actions() { return *m_window.editActions(); }
    std::string clipboard() const { return QGuiApplication::clipboard()->text().toStdString(); }

    studio::MainWindow m_window;
};

TEST_F(EditActionsTest, CopyPutsTheSubtreeOnTheClipboardAsPlanText) {
    open(QStringLiteral("synchronisation.yalta"));
    EXPECT_FALSE(actions().copyAction()->isEnabled()); // nothing selected
    scene().selectIds({"0.0.1"});
    EXPECT_TRUE(actions().copyAction()->isEnabled());

    actions().copyAction()->trigger();

    EXPECT_EQ(clipboard(), "(seq (act ActAtom act3) (act ActAtom act4))");
    // And back: the clipboard's text reads as the same instructions.
    const std::optional<std::vector<lang::Node>> back = parseInstructions(clipboard());
    ASSERT_TRUE(back.has_value());
    ASSERT_EQ(back->size(), 2u);
    EXPECT_EQ(lang::printNode((*back)[0]), "(act ActAtom act3)");
}

TEST_F(EditActionsTest, PasteACopiedSubtreeIntoAnotherBranch) {
    open(QStringLiteral("every_construct.yalta"));
    const std::string original = document().text();
    scene().selectIds({"0.1.0.0.1.1"}); // bras2's nested par
    actions().copy();
    const std::string copied = clipboard();
    // Its comment travels with it.
    EXPECT_EQ(copied, "; bras2 keeps the next part in view while the vision system measures it\n"
                      "(par none (seq (act ActCont b2_suivi)) (seq (act ActAtom mesure)))");

    scene().selectIds({"0.1.0.0.0.0"}); // b1_approche, in the first branch
    ASSERT_TRUE(actions().paste());

    // issue 18: the copy acts through fresh instances declared like the originals, so the
    // plan still checks (it used to have the same instances twice, and errors).
    const lang::Node *pasted = document().findNode("0.1.0.0.0.1");
    ASSERT_NE(pasted, nullptr);
    EXPECT_EQ(lang::printNode(*pasted),
              "; bras2 keeps the next part in view while the vision system measures it\n"
              "(par none (seq (act ActCont b2_suivi_2)) (seq (act ActAtom mesure_2)))");
    EXPECT_EQ(document().errorCount(), 0) << document().firstError();
    EXPECT_NE(
        document().text().find("(action b2_suivi_2 suivre (effecteur bras2) (objet suivante))"),
        std::string::npos);
    EXPECT_EQ(clipboard(), copied); // the clipboard keeps the plain plan text
    EXPECT_EQ(scene().selectedIds(), std::vector<std::string>{"0.1.0.0.0.1"});
    ASSERT_NE(scene().nodeItem("0.1.0.0.0.1"), nullptr); // the diagram followed

    // One undo step takes the paste and its declarations away.
    document().undoStack()->undo();
    EXPECT_EQ(document().text(), original);
}

TEST_F(EditActionsTest, APastedParGetsItsOwnSyncGraphAndAlternativesTheirOwnNumbers) {
    open(QStringLiteral("every_construct.yalta"));
    scene().selectIds({"0.1.0.0"}); // the par of G_cycle
    actions().copy();
    ASSERT_TRUE(actions().paste()); // after itself

    const lang::Node *pasted = document().findNode("0.1.0.1");
    ASSERT_NE(pasted, nullptr);
    ASSERT_EQ(pasted->kind, lang::NodeKind::Par);
    EXPECT_EQ(pasted->name.text, "G_cycle_2");
    EXPECT_NE(document().text().find("(sync G_cycle_2 (with b1_approche_2 b2_attente_2) "
                                     "(before b1_transport_2 b2_recul_2))"),
              std::string::npos)
        << document().text();
    EXPECT_EQ(document().errorCount(), 0) << document().firstError();

    // An alternative pasted beside itself takes the next number.
    QGuiApplication::clipboard()->setText(QStringLiteral("(alt 1 (seq nothing) (seq nothing))"));
    scene().selectIds({"0.0"});
    ASSERT_TRUE(actions().paste());
    EXPECT_EQ(document().findNode("0.1")->kind, lang::NodeKind::Alt);
    EXPECT_NE(document().findNode("0.1")->name.text, "1");
    EXPECT_EQ(document().errorCount(), 0) << document().firstError();
}

TEST_F(EditActionsTest, TextFromATextEditorPastes) {
    open(QStringLiteral("synchronisation.yalta"));
    // As a person might have typed it: a comment, other line breaks.
    QGuiApplication::clipboard()->setText(
        QStringLiteral("; two more\n(act ActAtom act1)\n   nothing"));
    scene().selectIds({"0.0.2"}); // a branch seq: paste goes at its end
    ASSERT_TRUE(actions().paste());
    // The comment is kept, above the instruction it stood before; act1 being in the plan
    // already, the pasted one is a fresh instance declared like it (issue 18).
    EXPECT_EQ(lang::printNode(*document().findNode("0.0.2")),
              "(seq\n  (act ActAtom act5)\n  (act ActAtom act6)\n  ; two more\n"
              "  (act ActAtom act1_2)\n  nothing)");
}

TEST_F(EditActionsTest, PastingWhatIsNoPlanTextDoesNothing) {
    open(QStringLiteral("synchronisation.yalta"));
    const std::string original = document().text();
    for (const char *text : {"hello", "(act ActAtom", "(class c (kind atomic))", ""}) {
        QGuiApplication::clipboard()->setText(QString::fromUtf8(text));
        EXPECT_FALSE(actions().paste()) << text;
    }
    EXPECT_EQ(document().text(), original);
    EXPECT_EQ(document().undoStack()->count(), 0);
}

TEST_F(EditActionsTest, DeleteKeyInTheDiagramDeletesTheSelectionInOneUndoStep) {
    open(QStringLiteral("synchronisation.yalta"));
    m_window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_window));
    const std::string original = document().text();
    scene().selectIds({"0.0.0.0", "0.0.2"}); // act1, and the third branch
    m_window.diagramPane()->view()->setFocus();

    QTest::keyClick(m_window.diagramPane()->view()->viewport(), Qt::Key_Delete);

    const lang::Node *par = document().findNode("0.0");
    ASSERT_NE(par, nullptr);
    EXPECT_EQ(par->children.size(), 2u);
    EXPECT_EQ(lang::printNode(par->children[0]), "(seq (act ActAtom act2))");
    EXPECT_TRUE(scene().selectedIds().empty());
    EXPECT_EQ(document().undoStack()->count(), 1);
    document().undoStack()->undo();
    EXPECT_EQ(document().text(), original);
}

TEST_F(EditActionsTest, CutCopiesThenDeletes) {
    open(QStringLiteral("synchronisation.yalta"));
    scene().selectIds({"0.0.1.1", "0.0.1"}); // act4 inside its selected branch: one subtree
    EXPECT_EQ(actions().selectedSubtrees(), std::vector<std::string>{"0.0.1"});
    actions().cut();
    EXPECT_EQ(clipboard(), "(seq (act ActAtom act3) (act ActAtom act4))");
    EXPECT_EQ(document().findNode("0.0")->children.size(), 2u);
}

// issue 18: after a click on a diagnostic the text view has the focus; Ctrl+Z still undoes
// the document's last edit (the view's own undo is for text typed and not applied).
TEST_F(EditActionsTest, UndoActsOnTheDocumentWhenTheTextViewHasTheFocus) {
    open(QStringLiteral("synchronisation.yalta"));
    m_window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&m_window));
    const std::string original = document().text();
    scene().selectIds({"0.0.0.0"});
    actions().deleteSelection();
    ASSERT_NE(document().text(), original);
    m_window.textView()->setFocus();
    ASSERT_TRUE(m_window.textView()->hasFocus());

    QTest::keySequence(m_window.textView(), QKeySequence(QKeySequence::Undo));

    EXPECT_EQ(document().text(), original);
    EXPECT_FALSE(m_window.isWindowModified());
    QTest::keySequence(m_window.textView(), QKeySequence(QKeySequence::Redo));
    EXPECT_NE(document().text(), original); // redone
}

TEST_F(EditActionsTest, EditsMarkTheWindowModified) {
    open(QStringLiteral("synchronisation.yalta"));
    EXPECT_FALSE(m_window.isWindowModified());
    scene().selectIds({"0.0.0.0"});
    actions().deleteSelection();
    EXPECT_TRUE(m_window.isWindowModified());
    document().undoStack()->undo();
    EXPECT_FALSE(m_window.isWindowModified());
}

} // namespace
} // namespace yalta::editor
