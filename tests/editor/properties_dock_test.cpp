#include "editor/commands/set_actual_command.h"
#include "editor/commands/set_node_name_command.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/plan_document.h"
#include "editor/properties_dock.h"
#include "lang/printer.h"
#include "tests/editor/plan_files.h"

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

class PropertiesDockTest : public ::testing::Test {
protected:
    void open(const QString &example) {
        ASSERT_TRUE(m_document.load(QStringLiteral(YALTA_SOURCE_DIR "/plans/") + example).ok());
        m_scene.showPlan(m_document.program());
        // The studio's diagram pane relays out on each change; here the test's scene does.
        QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                         [this] { m_scene.showPlan(m_document.program()); });
    }
    void select(const std::string &id) { m_scene.selectIds({id}); }
    template<class T>
    T *field(const QString &name) {
        T *widget = m_dock.findChild<T *>(name);
        EXPECT_NE(widget, nullptr) << name.toStdString();
        return widget;
    }
    // Types into a line edit and presses Enter, as a user would.
    void type(QLineEdit *edit, const QString &text) {
        edit->selectAll();
        QTest::keyClicks(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    }
    void choose(QComboBox *combo, const QString &text) {
        combo->setCurrentText(text);
        emit combo->textActivated(text);
    }

    PlanDocument m_document;
    diagram::DiagramScene m_scene;
    PropertiesDock m_dock{&m_document, &m_scene};
};

TEST_F(PropertiesDockTest, WithoutASelectionShowsThePlansNameAndParameters) {
    open(QStringLiteral("connecteurs.yalta"));
    EXPECT_TRUE(m_dock.nodeId().empty());
    QLineEdit *name = field<QLineEdit>(QStringLiteral("planNameEdit"));
    ASSERT_NE(name, nullptr);
    EXPECT_EQ(name->text(), QStringLiteral("connecteurs"));
    QLineEdit *rdv = field<QLineEdit>(QStringLiteral("planParam_RDV"));
    ASSERT_NE(rdv, nullptr);
    EXPECT_EQ(rdv->text(), QStringLiteral("(vec 0.4 0 0.3)"));
    const std::string original = m_document.text();

    type(name, QStringLiteral("assemblage"));
    EXPECT_EQ(m_document.program().plan->name.text, "assemblage");
    type(field<QLineEdit>(QStringLiteral("planParam_RDV")), QStringLiteral("(vec 0.5 0 0.3)"));
    EXPECT_NE(m_document.text().find("(RDV (vec 0.5 0 0.3))"), std::string::npos);
    const auto add = [this](const QString &param, const QString &value) {
        field<QLineEdit>(QStringLiteral("newPlanParamName"))->setText(param);
        field<QLineEdit>(QStringLiteral("newPlanParamValue"))->setText(value);
        field<QPushButton>(QStringLiteral("addPlanParamButton"))->click();
    };
    add(QStringLiteral("vitesse"), QStringLiteral("0.2"));
    ASSERT_EQ(m_document.program().plan->params.size(), 6u);
    EXPECT_EQ(m_document.program().plan->params.back().name.text, "vitesse");

    // Refused, saying why, and nothing changes.
    const std::string before = m_document.text();
    add(QStringLiteral("bras1"), QStringLiteral("1"));
    EXPECT_EQ(field<QLabel>(QStringLiteral("planMessage"))->text(),
              QStringLiteral("the plan has a parameter 'bras1' already"));
    add(QStringLiteral("lent"), QStringLiteral("(vec 1"));
    EXPECT_TRUE(field<QLabel>(QStringLiteral("planMessage"))->text().contains("no expression"));
    type(field<QLineEdit>(QStringLiteral("planNameEdit")), QStringLiteral("2x"));
    EXPECT_TRUE(field<QLabel>(QStringLiteral("planMessage"))->text().startsWith("'2x' is no name"));
    EXPECT_EQ(m_document.text(), before);

    field<QPushButton>(QStringLiteral("removePlanParam_vitesse"))->click();
    EXPECT_EQ(m_document.program().plan->params.size(), 5u);
    // Four edits, four undo steps.
    for (int i = 0; i < 4; ++i)
        m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);
}

TEST_F(PropertiesDockTest, RenamesAnActionInstanceAndSetsItsClass) {
    open(QStringLiteral("every_construct.yalta"));
    select("0.1.0.0.0.0"); // b1_approche
    EXPECT_EQ(m_dock.nodeId(), "0.1.0.0.0.0");
    QLineEdit *instance = field<QLineEdit>(QStringLiteral("instanceEdit"));
    ASSERT_NE(instance, nullptr);
    EXPECT_EQ(instance->text(), QStringLiteral("b1_approche"));
    QComboBox *cls = field<QComboBox>(QStringLiteral("classCombo"));
    ASSERT_NE(cls, nullptr);
    EXPECT_EQ(cls->currentText(), QStringLiteral("aller"));

    type(instance, QStringLiteral("b2_recul"));
    EXPECT_EQ(m_document.findNode("0.1.0.0.0.0")->name.text, "b2_recul");
    EXPECT_EQ(m_document.undoStack()->count(), 1);

    m_document.undoStack()->undo();
    select("0.1.0.0.0.0");
    choose(field<QComboBox>(QStringLiteral("classCombo")), QStringLiteral("lacher"));
    EXPECT_EQ(m_document.program().findAction("b1_approche")->className.text, "lacher");
}

TEST_F(PropertiesDockTest, EditsAnActualParameterExpression) {
    open(QStringLiteral("every_construct.yalta"));
    select("0.1.0.0.0.0"); // b1_approche: aller (effecteur bras1) (ou piece) (mode "auto")
    QLineEdit *mode = field<QLineEdit>(QStringLiteral("param_mode"));
    ASSERT_NE(mode, nullptr);
    EXPECT_EQ(mode->text(), QStringLiteral("\"auto\""));
    QLineEdit *ou = field<QLineEdit>(QStringLiteral("param_ou"));
    ASSERT_NE(ou, nullptr);
    EXPECT_EQ(ou->text(), QStringLiteral("piece"));

    type(ou, QStringLiteral("(vec 0.1 0.2 0.3)"));

    EXPECT_NE(m_document.text().find(
                  "(action b1_approche aller (effecteur bras1) (ou (vec 0.1 0.2 0.3))"),
              std::string::npos);
    // The rebuilt form shows the new value.
    EXPECT_EQ(field<QLineEdit>(QStringLiteral("param_ou"))->text(),
              QStringLiteral("(vec 0.1 0.2 0.3)"));
}

TEST_F(PropertiesDockTest, EditsTheSyncRulesOfAPar) {
    open(QStringLiteral("synchronisation.yalta"));
    select("0.0");
    EXPECT_EQ(field<QComboBox>(QStringLiteral("syncCombo"))->currentText(), QStringLiteral("G1"));
    QPushButton *remove = field<QPushButton>(QStringLiteral("removeRule_0"));
    ASSERT_NE(remove, nullptr);
    remove->click();
    EXPECT_EQ(m_document.program().findSync("G1")->rules.size(), 2u);

    select("0.0");
    field<QComboBox>(QStringLiteral("newRuleKind"))->setCurrentText(QStringLiteral("with"));
    field<QComboBox>(QStringLiteral("newRuleFirst"))->setCurrentText(QStringLiteral("act1"));
    field<QComboBox>(QStringLiteral("newRuleSecond"))->setCurrentText(QStringLiteral("act3"));
    field<QPushButton>(QStringLiteral("addRuleButton"))->click();
    EXPECT_NE(
        m_document.text().find("(sync G1 (before act1 act5) (before act4 act6) (with act1 act3))"),
        std::string::npos);
    EXPECT_EQ(m_document.undoStack()->count(), 2);
}

TEST_F(PropertiesDockTest, SetsTheConditionsOfACondAndATq) {
    open(QStringLiteral("every_construct.yalta"));
    select("0.1.0.1");
    QComboBox *otherwise = field<QComboBox>(QStringLiteral("guard_2"));
    ASSERT_NE(otherwise, nullptr);
    EXPECT_EQ(otherwise->currentText(), QStringLiteral("T"));
    choose(otherwise, QStringLiteral("piece_lourde"));
    EXPECT_EQ(m_document.findNode("0.1.0.1")->guards[2].condition.text, "piece_lourde");

    select("0.1");
    QComboBox *loop = field<QComboBox>(QStringLiteral("guard_0"));
    ASSERT_NE(loop, nullptr);
    EXPECT_EQ(loop->currentText(), QStringLiteral("encore"));
}

TEST_F(PropertiesDockTest, AddsMovesAndRemovesBranches) {
    open(QStringLiteral("every_construct.yalta"));
    const std::string original = m_document.text();
    // The cond 0.1.0.1 has three branches, the last `otherwise`: a new one goes before it,
    // guarded by the first declared condition.
    select("0.1.0.1");
    field<QPushButton>(QStringLiteral("addBranchButton"))->click();
    const lang::Node *cond = m_document.findNode("0.1.0.1");
    ASSERT_EQ(cond->children.size(), 4u);
    EXPECT_EQ(cond->guards[2].condition.text, m_document.program().conditions.front().name.text);
    EXPECT_TRUE(cond->guards[3].isOtherwise());
    EXPECT_EQ(cond->children[2].children.front().kind, lang::NodeKind::Nothing);

    // The new branch, one place left: its guard goes with it.
    select("0.1.0.1.2");
    EXPECT_TRUE(field<QPushButton>(QStringLiteral("moveBranchRight"))->isEnabled());
    const std::string first = m_document.findNode("0.1.0.1")->guards[1].condition.text;
    field<QPushButton>(QStringLiteral("moveBranchLeft"))->click();
    cond = m_document.findNode("0.1.0.1");
    EXPECT_EQ(cond->children[1].children.front().kind, lang::NodeKind::Nothing);
    EXPECT_EQ(cond->guards[2].condition.text, first);
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.1.0.1.1"});
    // And removed.
    field<QPushButton>(QStringLiteral("removeBranchButton"))->click();
    EXPECT_EQ(m_document.findNode("0.1.0.1")->children.size(), 3u);
    for (int i = 0; i < 3; ++i)
        m_document.undoStack()->undo();
    EXPECT_EQ(m_document.text(), original);

    // The first branch cannot go further left.
    select("0.1.0.1.0");
    EXPECT_FALSE(field<QPushButton>(QStringLiteral("moveBranchLeft"))->isEnabled());
}

TEST_F(PropertiesDockTest, SetsAReactEventAndAnAltNumber) {
    open(QStringLiteral("every_construct.yalta"));
    select("0.0");
    choose(field<QComboBox>(QStringLiteral("eventCombo")), QStringLiteral("reprise"));
    EXPECT_EQ(m_document.findNode("0.0")->name.text, "reprise");
    select("0.2");
    type(field<QLineEdit>(QStringLiteral("altNumberEdit")), QStringLiteral("9"));
    EXPECT_EQ(m_document.findNode("0.2")->name.text, "9");
}

// Issue 15: the form follows the edits that can change it. An edit of another node leaves
// its widgets as they are; an edit of the node shown, or of its declaration, makes it anew.
TEST_F(PropertiesDockTest, AnEditOfAnotherNodeLeavesTheFormUntouched) {
    test::PlanFiles files;
    const std::string plan =
        "(class step (kind atomic) (params speed))\n"
        "(action a step (speed 1)) (action b step (speed 2))\n"
        "(action c step (speed 3))\n"
        "(plan p (params) (seq (act ActAtom a) (act ActAtom b) (act ActAtom c)))\n";
    ASSERT_TRUE(m_document.load(files.write(QStringLiteral("three.yalta"), plan)).ok());
    m_scene.showPlan(m_document.program());
    QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                     [this] { m_scene.showPlan(m_document.program()); });
    select("0.0");
    ASSERT_EQ(m_dock.nodeId(), "0.0");
    const QWidget *form = m_dock.widget();
    QLineEdit *instance = field<QLineEdit>(QStringLiteral("instanceEdit"));
    QLineEdit *speed = field<QLineEdit>(QStringLiteral("param_speed"));
    ASSERT_NE(speed, nullptr);
    const int built = m_dock.formsBuilt();

    m_document.undoStack()->push(new commands::SetNodeNameCommand(&m_document, "0.2", "b"));
    ASSERT_EQ(m_document.findNode("0.2")->name.text, "b");
    EXPECT_EQ(m_dock.formsBuilt(), built);
    EXPECT_EQ(m_dock.widget(), form);
    EXPECT_EQ(field<QLineEdit>(QStringLiteral("instanceEdit")), instance);
    m_document.undoStack()->undo();
    EXPECT_EQ(m_dock.formsBuilt(), built);
    EXPECT_EQ(m_dock.widget(), form);

    // Another instance's declaration: nothing the form reads.
    m_document.undoStack()->push(
        new commands::SetActualCommand(&m_document, "b", "speed", "7", {}));
    EXPECT_EQ(m_dock.formsBuilt(), built);
    EXPECT_EQ(m_dock.widget(), form);

    // The declaration of the instance shown: its actual is shown anew.
    m_document.undoStack()->push(
        new commands::SetActualCommand(&m_document, "a", "speed", "5", {}));
    EXPECT_EQ(m_dock.formsBuilt(), built + 1);
    ASSERT_NE(field<QLineEdit>(QStringLiteral("param_speed")), nullptr);
    EXPECT_EQ(field<QLineEdit>(QStringLiteral("param_speed"))->text(), QStringLiteral("5"));
    // The node shown itself.
    m_document.undoStack()->push(new commands::SetNodeNameCommand(&m_document, "0.0", "c"));
    EXPECT_EQ(m_dock.formsBuilt(), built + 2);
    EXPECT_EQ(field<QLineEdit>(QStringLiteral("instanceEdit"))->text(), QStringLiteral("c"));
}

} // namespace
} // namespace yalta::editor
