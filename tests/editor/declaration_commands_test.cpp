// The declaration commands: redo gives state A, undo the original, redo A again; uses
// refuse removals with their reason; a class body is edited through the term commands
// with class-scoped ids; and the declarations of the report's §4.1 plan built from an
// empty document through these commands alone.

#include "editor/class_field_text.h"
#include "editor/commands/add_declaration_command.h"
#include "editor/commands/declaration_table.h"
#include "editor/commands/delete_node_command.h"
#include "editor/commands/insert_nodes_command.h"
#include "editor/commands/node_path.h"
#include "editor/commands/remove_declaration_command.h"
#include "editor/commands/rename_declaration_command.h"
#include "editor/commands/replace_declaration_command.h"
#include "editor/declaration_text.h"
#include "editor/plan_document.h"
#include "lang/printer.h"
#include "tests/editor/example_plans.h"
#include "tests/editor/plan_files.h"

#include <QUndoStack>
#include <gtest/gtest.h>
#include <sstream>

namespace yalta::editor::commands {
namespace {

using Kind = DeclarationKind;

lang::Program fragment(Kind kind, const std::string &text) {
    Result<lang::Program> parsed = parseDeclaration(kind, text);
    EXPECT_TRUE(parsed.ok()) << text << ": " << parsed.error();
    return parsed.ok() ? std::move(parsed).value() : lang::Program{};
}

lang::Node act(const std::string &name) {
    lang::Node node;
    node.kind = lang::NodeKind::Act;
    node.name.text = name;
    return node;
}

// Canonical text without any comment line, indented or not.
std::string withoutComments(const std::string &text) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
        const std::size_t first = line.find_first_not_of(' ');
        if (first == std::string::npos || line[first] != ';')
            out += line + '\n';
    }
    return out;
}

class DeclarationCommandsTest : public ::testing::Test {
protected:
    void open(const std::string &example) {
        ASSERT_TRUE(
            m_document
                .load(QStringLiteral(YALTA_SOURCE_DIR "/plans/") + QString::fromStdString(example))
                .ok());
        ASSERT_TRUE(m_document.syntaxOk());
    }

    // Pushes the command and checks redo -> A, undo -> original, redo -> A, and that the
    // saved text is A; returns A.
    std::string redoUndoRedo(QUndoCommand *command) {
        QUndoStack &stack = *m_document.undoStack();
        stack.clear();
        const std::string original = m_document.text();
        stack.push(command);
        EXPECT_EQ(stack.count(), 1) << "the command did not apply";
        const std::string a = m_document.text();
        EXPECT_NE(a, original);
        EXPECT_TRUE(m_document.syntaxOk()) << a;
        stack.undo();
        EXPECT_EQ(m_document.text(), original);
        stack.redo();
        EXPECT_EQ(m_document.text(), a);
        const QString saved = m_files.path(QStringLiteral("saved.yalta"));
        EXPECT_TRUE(m_document.save(saved).ok());
        EXPECT_EQ(test::readPlanText(saved), a);
        return a;
    }

    // Pushes a command that must be refused: nothing changes.
    void refused(QUndoCommand *command) {
        QUndoStack &stack = *m_document.undoStack();
        stack.clear();
        const std::string original = m_document.text();
        stack.push(command);
        EXPECT_EQ(stack.count(), 0);
        EXPECT_EQ(m_document.text(), original);
    }

    bool hasDiagnostic(const std::string &needle) const {
        for (const lang::Diagnostic &d : m_document.diagnostics())
            if (d.message.find(needle) != std::string::npos)
                return true;
        return false;
    }

    test::PlanFiles m_files;
    PlanDocument m_document;
};

TEST_F(DeclarationCommandsTest, AddRenameEditRemoveACondition) {
    open("every_construct.yalta");
    std::string a = redoUndoRedo(
        new AddDeclarationCommand(&m_document, Kind::Condition, {},
                                  fragment(Kind::Condition, "(condition c9 (held \"x\"))")));
    EXPECT_NE(a.find("(condition c9 (held \"x\"))"), std::string::npos) << a;
    EXPECT_TRUE(hasDiagnostic("c9")); // unused: the checker sees it at once

    a = redoUndoRedo(new ReplaceDeclarationCommand(
        &m_document, {Kind::Condition, {}, "c9"},
        fragment(Kind::Condition, "(condition c9 (not (held \"x\")))")));
    EXPECT_NE(a.find("(condition c9 (not (held \"x\")))"), std::string::npos) << a;

    a = redoUndoRedo(new RenameDeclarationCommand(&m_document, {Kind::Condition, {}, "c9"}, "c10"));
    EXPECT_NE(a.find("(condition c10 "), std::string::npos);

    a = redoUndoRedo(new RemoveDeclarationCommand(&m_document, {Kind::Condition, {}, "c10"}));
    EXPECT_EQ(a.find("c10"), std::string::npos);
}

TEST_F(DeclarationCommandsTest, EditARelationAndAnInstance) {
    open("connecteurs.yalta");
    std::string a = redoUndoRedo(
        new ReplaceDeclarationCommand(&m_document, {Kind::Relation, {}, "linked"},
                                      fragment(Kind::Relation, "(relation linked 3)")));
    EXPECT_NE(a.find("(relation linked 3)"), std::string::npos);
    EXPECT_GT(m_document.errorCount(), 0); // prendre's effect now has the wrong arity

    a = redoUndoRedo(new ReplaceDeclarationCommand(
        &m_document, {Kind::Instance, "chercher", "aller_retour"},
        fragment(Kind::Instance, "(action aller_retour aller (effecteur effecteur) (ou ou) "
                                 "(mode \"semi\"))")));
    EXPECT_NE(a.find("(action aller_retour aller (effecteur effecteur) (ou ou) (mode \"semi\"))"),
              std::string::npos)
        << a;
    // Another name is no replacement.
    refused(new ReplaceDeclarationCommand(&m_document, {Kind::Instance, {}, "assemblage"},
                                          fragment(Kind::Instance, "(action autre assembler)")));
    a = redoUndoRedo(new AddDeclarationCommand(&m_document, Kind::Instance, "assembler",
                                               fragment(Kind::Instance, "(action extra tourner)")));
    EXPECT_NE(a.find("  (action extra tourner)\n  (body"), std::string::npos) << a;
    refused(new AddDeclarationCommand(&m_document, Kind::Instance, "aller",
                                      fragment(Kind::Instance, "(action extra2 tourner)")));
}

TEST_F(DeclarationCommandsTest, RenamingAConditionRenamesItsGuards) {
    open("every_construct.yalta");
    const std::string a = redoUndoRedo(
        new RenameDeclarationCommand(&m_document, {Kind::Condition, {}, "piece_lourde"}, "lourde"));
    EXPECT_EQ(a.find("piece_lourde"), std::string::npos);
    EXPECT_NE(a.find("(condition lourde)"), std::string::npos) << a;
    EXPECT_EQ(m_document.errorCount(), 0);
}

TEST_F(DeclarationCommandsTest, RemovingWhatIsUsedIsRefusedWithTheReason) {
    open("connecteurs.yalta");
    const lang::Program &program = m_document.program();
    Status status = canRemove(program, {Kind::Class, {}, "aller"});
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error(), "'aller' is used by the action aller_objet of the class chercher");
    refused(new RemoveDeclarationCommand(&m_document, {Kind::Class, {}, "aller"}));

    status = canRemove(program, {Kind::Relation, {}, "busy"});
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error(), "'busy' is used by the class aller");
    refused(new RemoveDeclarationCommand(&m_document, {Kind::Relation, {}, "busy"}));

    status = canRemove(program, {Kind::Instance, "chercher", "prendre_objet"});
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error(), "'prendre_objet' is used by the body of chercher");
    refused(
        new RemoveDeclarationCommand(&m_document, {Kind::Instance, "chercher", "prendre_objet"}));

    // A name taken, or no name at all.
    EXPECT_FALSE(canRename(program, {Kind::Class, {}, "aller"}, "prendre").ok());
    EXPECT_FALSE(canAdd(program, Kind::Event, {}, "a.b").ok());
    refused(new RenameDeclarationCommand(&m_document, {Kind::Class, {}, "aller"}, "prendre"));
}

TEST_F(DeclarationCommandsTest, EventsAndTheirReacts) {
    open("every_construct.yalta");
    const std::string event = m_document.program().events.front().name.text;
    EXPECT_FALSE(canRemove(m_document.program(), {Kind::Event, {}, event}).ok());
    std::string a = redoUndoRedo(
        new RenameDeclarationCommand(&m_document, {Kind::Event, {}, event}, "signal2"));
    EXPECT_NE(a.find("(react signal2)"), std::string::npos) << a;
    a = redoUndoRedo(new ReplaceDeclarationCommand(
        &m_document, {Kind::Event, {}, "signal2"},
        fragment(Kind::Event, "(event signal2 \"a new description\")")));
    EXPECT_NE(a.find("(event signal2 \"a new description\")"), std::string::npos) << a;
    EXPECT_EQ(m_document.errorCount(), 0);
}

TEST_F(DeclarationCommandsTest, RenamingAClassRenamesItsInstancesClass) {
    open("connecteurs.yalta");
    const std::string a =
        redoUndoRedo(new RenameDeclarationCommand(&m_document, {Kind::Class, {}, "aller"}, "go"));
    EXPECT_NE(a.find("(class go\n"), std::string::npos);
    EXPECT_NE(a.find("(action aller_objet go "), std::string::npos) << a;
    EXPECT_NE(a.find("(action aller_retour go "), std::string::npos);
    EXPECT_EQ(m_document.errorCount(), 0);
}

TEST_F(DeclarationCommandsTest, RenamingALocalInstanceRenamesItsActsInTheBody) {
    open("connecteurs.yalta");
    const std::string a = redoUndoRedo(new RenameDeclarationCommand(
        &m_document, {Kind::Instance, "chercher", "prendre_objet"}, "saisir"));
    EXPECT_NE(a.find("(action saisir prendre "), std::string::npos);
    EXPECT_NE(a.find("(act ActAtom saisir)"), std::string::npos) << a;
    EXPECT_EQ(m_document.errorCount(), 0);
}

TEST_F(DeclarationCommandsTest, EditAClassFieldByField) {
    open("connecteurs.yalta");
    const lang::ClassDecl aller = *m_document.program().findClass("aller");
    EXPECT_EQ(classFieldText(aller, ClassField::Params), "effecteur ou mode");
    EXPECT_EQ(classFieldText(aller, ClassField::Duration), "0.5 20");
    EXPECT_EQ(classFieldText(aller, ClassField::Primitive),
              "move (effector effecteur) (target ou)");
    EXPECT_EQ(classFieldText(aller, ClassField::Pre), "(not (busy effecteur))");
    EXPECT_EQ(classFieldText(aller, ClassField::Effects), "(add (at effecteur ou))");
    EXPECT_EQ(classFieldText(aller, ClassField::Rules).rfind("(rule securite (when (and", 0), 0u);

    Result<lang::ClassDecl> edited = withClassField(aller, ClassField::Duration, "1 inf");
    ASSERT_TRUE(edited.ok()) << edited.error();
    lang::Program replaced;
    replaced.classes.push_back(edited.value());
    const std::string a = redoUndoRedo(
        new ReplaceDeclarationCommand(&m_document, {Kind::Class, {}, "aller"}, replaced));
    EXPECT_NE(a.find("(duration 1 inf)"), std::string::npos) << a;
    EXPECT_NE(a.find("; Aller (report §4.1)"), std::string::npos); // comments stay

    // A bad expression is refused with the parser's message; nothing changes.
    Result<lang::ClassDecl> bad =
        withClassField(*m_document.program().findClass("aller"), ClassField::Pre, "(not (busy");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().find("line "), std::string::npos) << bad.error();
    // More than the field is refused too.
    EXPECT_FALSE(withClassField(aller, ClassField::Duration, "1 2) (mode semi").ok());
    EXPECT_FALSE(withClassField(aller, ClassField::Kind, "").ok());
    // Clearing a clause removes it.
    Result<lang::ClassDecl> cleared =
        withClassField(*m_document.program().findClass("aller"), ClassField::Effects, "");
    ASSERT_TRUE(cleared.ok());
    EXPECT_TRUE(cleared.value().effects.empty());
    // Turning it composite gives it a body to edit.
    Result<lang::ClassDecl> composite =
        withClassField(*m_document.program().findClass("aller"), ClassField::Kind, "composite");
    ASSERT_TRUE(composite.ok());
    ASSERT_TRUE(composite.value().body.has_value());
}

TEST_F(DeclarationCommandsTest, ParseDeclarationSaysWhatIsWrong) {
    Result<lang::Program> bad = parseDeclaration(Kind::Condition, "(condition c1 (and x");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().rfind("1:", 0), 0u) << bad.error();
    EXPECT_FALSE(parseDeclaration(Kind::Condition, "(event e \"x\")").ok());
    EXPECT_FALSE(parseDeclaration(Kind::Event, "(event e \"x\") (event f \"y\")").ok());
    EXPECT_TRUE(parseDeclaration(Kind::Relation, "(relation at 2)").ok());
}

TEST_F(DeclarationCommandsTest, TermCommandsAddressAClassBody) {
    open("connecteurs.yalta");
    ASSERT_NE(m_document.findNode("chercher:0.1"), nullptr);
    EXPECT_EQ(m_document.findNode("chercher:0.1")->name.text, "prendre_objet");
    EXPECT_EQ(m_document.findNode("nosuch:0.1"), nullptr);
    std::string a = redoUndoRedo(new DeleteNodeCommand(&m_document, "chercher:0.1"));
    EXPECT_NE(a.find("(body (seq (act ActAtom aller_objet) (act ActAtom aller_retour)))"),
              std::string::npos)
        << a;
    redoUndoRedo(new InsertNodesCommand(&m_document, "assembler:0", 3, {act("aligner_objets")}));
    ASSERT_NE(m_document.findNode("assembler:0.3"), nullptr);
    EXPECT_EQ(m_document.findNode("assembler:0.3")->name.text, "aligner_objets");
    EXPECT_EQ(m_document.program().findClass("assembler")->body->children.size(), 4u);
    // The main plan's ids are as they were.
    EXPECT_EQ(m_document.findNode("0.1")->name.text, "assemblage");
}

// The report's §4.1 plan (plans/connecteurs.yalta): its relations, classes (field by
// field), composite bodies and instances, from an empty document through the commands
// alone; the declarations are the file's, after fmt.
TEST_F(DeclarationCommandsTest, BuildTheConnectorDeclarationsThroughCommands) {
    ASSERT_TRUE(m_document.load(m_files.write(QStringLiteral("empty.yalta"), "")).ok());
    const lang::Program expectedProgram =
        test::loadExample(QStringLiteral(YALTA_SOURCE_DIR "/plans/connecteurs.yalta"));
    QUndoStack &stack = *m_document.undoStack();
    int pushed = 0;
    const auto push = [&](QUndoCommand *command) {
        stack.push(command);
        ++pushed;
        EXPECT_EQ(stack.count(), pushed) << command->text().toStdString();
    };
    for (const lang::RelationDecl &relation : expectedProgram.relations)
        push(new AddDeclarationCommand(
            &m_document, Kind::Relation, {},
            fragment(Kind::Relation, "(relation " + relation.name.text + " "
                                         + std::to_string(relation.arity) + ")")));

    const ClassField fields[] = {ClassField::Params,    ClassField::Duration, ClassField::Mode,
                                 ClassField::Primitive, ClassField::Pre,      ClassField::Rules,
                                 ClassField::Effects};
    for (const lang::ClassDecl &cls : expectedProgram.classes) {
        push(new AddDeclarationCommand(&m_document, Kind::Class, {},
                                       newClassFragment(cls.name.text, *cls.kind)));
        // Each field typed as the class library's field shows it.
        for (ClassField field : fields) {
            const std::string text = classFieldText(cls, field);
            if (text.empty())
                continue;
            Result<lang::ClassDecl> edited =
                withClassField(*m_document.program().findClass(cls.name.text), field, text);
            ASSERT_TRUE(edited.ok()) << text << ": " << edited.error();
            lang::Program replaced;
            replaced.classes.push_back(std::move(edited).value());
            push(new ReplaceDeclarationCommand(&m_document, {Kind::Class, {}, cls.name.text},
                                               std::move(replaced)));
        }
        for (const lang::ActionDecl &local : cls.actions) {
            lang::Program instance;
            instance.actions.push_back(local);
            push(new AddDeclarationCommand(
                &m_document, Kind::Instance, cls.name.text,
                fragment(Kind::Instance, withoutComments(lang::print(instance)))));
        }
        if (cls.body) {
            std::vector<lang::Node> acts;
            for (const lang::Node &node : cls.body->children)
                acts.push_back(act(node.name.text));
            const std::string body = bodyNodeId(cls.name.text, "0");
            push(new InsertNodesCommand(&m_document, body, 0, acts));
            push(new DeleteNodeCommand(&m_document, body + "." + std::to_string(acts.size())));
        }
    }
    for (const lang::ActionDecl &action : expectedProgram.actions) {
        lang::Program instance;
        instance.actions.push_back(action);
        push(new AddDeclarationCommand(
            &m_document, Kind::Instance, {},
            fragment(Kind::Instance, withoutComments(lang::print(instance)))));
    }

    lang::Program declarations = expectedProgram;
    declarations.plan.reset();
    declarations.header.reset();
    EXPECT_EQ(m_document.text(), withoutComments(lang::print(declarations)));
    EXPECT_TRUE(m_document.syntaxOk());

    // And back to the empty document, one edit at a time.
    while (stack.canUndo())
        stack.undo();
    EXPECT_EQ(m_document.text(), "");
}

} // namespace
} // namespace yalta::editor::commands
