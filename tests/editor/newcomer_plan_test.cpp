// A newcomer builds the main plan of the report's §4.1 (plans/connecteurs.yalta) in a
// document that has only its declarations, with palette drops on insertion points, the
// keyboard and the properties dock, saves it, and gets the file's canonical text.

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram_keyboard.h"
#include "editor/drop_controller.h"
#include "editor/palette_dock.h"
#include "editor/plan_document.h"
#include "editor/properties_dock.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/palette_drop.h"
#include "tests/editor/plan_files.h"

#include <QLabel>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

namespace yalta::editor {
namespace {

using Kind = commands::InsertionTarget::Kind;

class NewcomerPlanTest : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string file =
            test::readPlanText(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
        // The declarations of the file, and a plan whose body is still empty.
        const std::size_t plan = file.find("(plan connecteurs");
        const std::size_t body = file.find("  (seq", plan);
        ASSERT_NE(body, std::string::npos);
        const QString empty =
            m_files.write(QStringLiteral("new.yalta"), file.substr(0, body) + "  (seq nothing))\n");
        ASSERT_TRUE(m_document.load(empty).ok());
        QObject::connect(&m_document, &PlanDocument::changed, &m_scene,
                         [this] { m_scene.showPlan(m_document.program()); });
        m_scene.showPlan(m_document.program());
        m_view.addActions({m_keyboard.moveUpAction(), m_keyboard.moveDownAction()});
        m_dock.acceptDropsOn(&m_view);
        m_view.resize(1000, 800);
        m_view.show();
        m_view.activateWindow();
        m_view.setFocus();
        ASSERT_TRUE(QTest::qWaitForWindowActive(&m_view));
    }

    // Drags the palette entry to the insertion point of target and drops it there, as the
    // mouse would: the view first scrolls the point into sight.
    void drop(const QString &entry, const commands::InsertionTarget &target) {
        test::dropPaletteEntry(m_dock, m_view, entry, test::insertionPointOf(m_scene, target));
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
    diagram::DiagramScene m_scene;
    diagram::DiagramView m_view{&m_scene};
    DiagramKeyboard m_keyboard{&m_document, &m_scene, &m_view};
    PaletteDock m_dock{&m_document, &m_scene};
    PropertiesDock m_properties{&m_document, &m_scene};
};

TEST_F(NewcomerPlanTest, BuildsTheConnectorAssemblyPlanAndSavesTheFilesText) {
    // The unused declared instances are offered by the palette.
    for (const char *instance : {"chercher_male", "chercher_femelle", "assemblage"})
        EXPECT_EQ(m_dock.list()->findItems(QString::fromLatin1(instance), Qt::MatchExactly).size(),
                  1)
            << instance;

    // The assembly first, in place of the empty body's nothing; then the par after it.
    drop(QStringLiteral("assemblage"), {Kind::Body, "0", 0});
    drop(QStringLiteral("par"), {Kind::Instruction, "0", 1});
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.1"});
    // The par goes first: Alt+Up on the selected par.
    QTest::keyClick(&m_view, Qt::Key_Up, Qt::AltModifier);
    EXPECT_EQ(m_scene.selectedIds(), std::vector<std::string>{"0.0"});
    // Each arm fetches its connector in its own branch.
    drop(QStringLiteral("chercher_male"), {Kind::Body, "0.0.0", 0});
    drop(QStringLiteral("chercher_femelle"), {Kind::Body, "0.0.1", 0});
    // The properties dock shows what was placed: a composite action of class chercher.
    EXPECT_EQ(m_properties.nodeId(), "0.0.1.0");
    const auto *title = m_properties.findChild<QLabel *>(QStringLiteral("propertiesTitle"));
    ASSERT_NE(title, nullptr);
    EXPECT_TRUE(title->text().contains(QStringLiteral("act")));
    // The palette no longer offers what the plan now uses.
    EXPECT_TRUE(m_dock.list()->findItems(QStringLiteral("assemblage"), Qt::MatchExactly).isEmpty());

    EXPECT_EQ(m_document.errorCount(), 0);
    EXPECT_EQ(m_document.warningCount(), 0);
    ASSERT_TRUE(m_document.save(m_files.path("connecteurs.yalta")).ok());
    const std::string expected =
        lang::print(lang::analyze(test::readPlanText(
                                      QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta")))
                        .program);
    EXPECT_EQ(test::readPlanText(m_files.path("connecteurs.yalta")), expected);

    // Reopened, it is the same text.
    PlanDocument reopened;
    ASSERT_TRUE(reopened.load(m_files.path("connecteurs.yalta")).ok());
    EXPECT_EQ(reopened.text(), expected);
}

} // namespace
} // namespace yalta::editor
