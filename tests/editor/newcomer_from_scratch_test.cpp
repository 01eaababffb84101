// The "done when": a newcomer draws the report's §4.1 plan from the window's new,
// empty document with the studio's panels alone (declarations typed into the
// Declarations dock and the class library, every term drawn by palette drops and the
// properties dock, the plan's name and parameters in the properties), saves it, reopens
// it, and gets plans/connecteurs.yalta's canonical text (its comments aside: a newcomer
// types none).

#include "editor/class_field_text.h"
#include "editor/class_library_dock.h"
#include "editor/declaration_list_page.h"
#include "editor/declarations_dock.h"
#include "lang/analysis.h"
#include "lang/printer.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/studio_fixture.h"

#include <QComboBox>
#include <QPushButton>

namespace yalta::editor {
namespace {

using Kind = commands::InsertionTarget::Kind;
using test::Actuals;

// The file as a newcomer would write it: no comments, and no `(yalta 1)` header (the
// studio's new document has none).
std::string expectedText(const std::string &file) {
    lang::Program program = lang::analyze(test::withoutCommentLines(file)).program;
    program.header.reset();
    return lang::print(program);
}

using NewcomerFromScratchTest = test::StudioFixture;

TEST_F(NewcomerFromScratchTest, DrawsTheConnectorAssemblyAndSavesTheFilesText) {
    const std::string file =
        test::readPlanText(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    const lang::Program model = lang::analyze(file).program;
    show();
    EXPECT_EQ(document().text(), "(plan main (params) (seq nothing))\n");

    // The relations, typed into the Declarations dock.
    DeclarationListPage &relations =
        *m_window.declarationsDock()->showPage(commands::DeclarationKind::Relation);
    for (const lang::RelationDecl &relation : model.relations)
        ASSERT_TRUE(relations
                        .add(QStringLiteral("(relation %1 %2)")
                                 .arg(QString::fromStdString(relation.name.text))
                                 .arg(relation.arity))
                        .ok());

    // The classes, made in the class library, each field typed as the library shows it.
    ClassLibraryDock &library = *m_window.classLibraryDock();
    for (const lang::ClassDecl &cls : model.classes) {
        const QString name = QString::fromStdString(cls.name.text);
        ASSERT_TRUE(library.createClass(name, *cls.kind).ok()) << cls.name.text;
        library.selectClass(name);
        for (ClassField field :
             {ClassField::Params, ClassField::Duration, ClassField::Mode, ClassField::Primitive,
              ClassField::Pre, ClassField::Rules, ClassField::Effects}) {
            const QString text = QString::fromStdString(classFieldText(cls, field));
            if (text.isEmpty())
                continue;
            QLineEdit *edit = library.fieldEdit(field);
            edit->setFocus();
            edit->selectAll();
            QTest::keyClicks(edit, text);
            QTest::keyClick(edit, Qt::Key_Return);
            EXPECT_EQ(library.fieldEdit(field)->text(), text) << library.message().toStdString();
        }
    }

    // The composites' bodies, drawn in their tabs.
    ASSERT_NE(openBody(QStringLiteral("chercher")), nullptr);
    placeAction(QStringLiteral("aller"), {Kind::Body, "chercher:0", 0},
                QStringLiteral("aller_objet"),
                {{"effecteur", "effecteur"}, {"ou", "ou"}, {"mode", "\"auto\""}});
    placeAction(QStringLiteral("prendre"), {Kind::Instruction, "chercher:0", 1},
                QStringLiteral("prendre_objet"),
                {{"effecteur", "effecteur"}, {"quoi", "objet"}, {"mode", "\"auto\""}});
    placeAction(QStringLiteral("aller"), {Kind::Instruction, "chercher:0", 2},
                QStringLiteral("aller_retour"),
                {{"effecteur", "effecteur"}, {"ou", "retour"}, {"mode", "\"auto\""}});
    drawAssemblerBody();

    // The plan: its name and parameters with nothing selected, then its term.
    tabs().setCurrentIndex(0);
    tabs().currentScene()->clearSelection();
    type(QStringLiteral("planNameEdit"), QStringLiteral("connecteurs"));
    for (const auto &[param, value] : Actuals{{"bras1", "\"bras1\""},
                                              {"bras2", "\"bras2\""},
                                              {"pos1", "*male.position"},
                                              {"pos2", "*femelle.position"},
                                              {"RDV", "(vec 0.4 0 0.3)"}}) {
        field<QLineEdit>(QStringLiteral("newPlanParamName"))->setText(param);
        field<QLineEdit>(QStringLiteral("newPlanParamValue"))->setText(value);
        field<QPushButton>(QStringLiteral("addPlanParamButton"))->click();
    }
    ASSERT_EQ(document().program().plan->params.size(), 5u);
    drop(QStringLiteral("par"), {Kind::Body, "0", 0});
    placeAction(QStringLiteral("chercher"), {Kind::Body, "0.0.0", 0},
                QStringLiteral("chercher_male"),
                {{"effecteur", "bras1"}, {"ou", "pos1"}, {"objet", "\"male\""}, {"retour", "RDV"}});
    placeAction(
        QStringLiteral("chercher"), {Kind::Body, "0.0.1", 0}, QStringLiteral("chercher_femelle"),
        {{"effecteur", "bras2"}, {"ou", "pos2"}, {"objet", "\"femelle\""}, {"retour", "RDV"}});
    placeAction(QStringLiteral("assembler"), {Kind::Instruction, "0", 1},
                QStringLiteral("assemblage"),
                {{"effecteur1", "bras1"},
                 {"objet1", "\"male\""},
                 {"effecteur2", "bras2"},
                 {"objet2", "\"femelle\""},
                 {"mode", "\"auto\""}});

    EXPECT_EQ(document().errorCount(), 0) << document().text();
    EXPECT_EQ(document().warningCount(), 0);
    ASSERT_TRUE(document().save(m_files.path("connecteurs.yalta")).ok());
    const std::string expected = expectedText(file);
    // What is compared is the whole plan: every declaration and term, without comments.
    EXPECT_EQ(expected.find(';'), std::string::npos);
    for (const char *part : {"(relation assembled 2)", "(rule securite",
                             "(action aller_retour aller (effecteur effecteur) (ou retour)",
                             "(action assemblage assembler", "(plan connecteurs",
                             "(par none (seq (act ActComp chercher_male))"})
        EXPECT_NE(expected.find(part), std::string::npos) << part;
    EXPECT_EQ(test::readPlanText(m_files.path("connecteurs.yalta")), expected);
    PlanDocument reopened;
    ASSERT_TRUE(reopened.load(m_files.path("connecteurs.yalta")).ok());
    EXPECT_EQ(reopened.text(), expected);
}

} // namespace
} // namespace yalta::editor
