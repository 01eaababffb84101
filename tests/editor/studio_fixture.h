#pragma once

// The studio's main window driven as a user drives it, for the tests that draw plans
// with the mouse and keyboard: palette drops on a diagram's insertion points, typing
// into the properties dock, composite bodies opened in their tabs.

#include "app/studio/main_window.h"
#include "editor/class_body_view.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram_tabs.h"
#include "editor/plan_document.h"
#include "editor/properties_dock.h"
#include "tests/editor/palette_drop.h"
#include "tests/editor/plan_files.h"

#include <QLineEdit>
#include <QTest>
#include <gtest/gtest.h>
#include <utility>
#include <vector>

namespace yalta::editor::test {

// Actual parameters as typed: (param, expression).
using Actuals = std::vector<std::pair<QString, QString>>;

class StudioFixture : public ::testing::Test {
protected:
    // Opens the plan text in the window, shown and active; show() alone keeps the new
    // document the window starts with.
    void open(const std::string &text) {
        ASSERT_TRUE(m_window.openFile(m_files.write(QStringLiteral("plan.yalta"), text)).ok());
        show();
    }
    void show() {
        m_window.resize(1400, 900);
        m_window.show();
        m_window.activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(&m_window));
    }
    PlanDocument &document() { return *m_window.document(); }
    DiagramTabs &tabs() { return *m_window.diagramTabs(); }
    PaletteDock &palette() { return *m_window.paletteDock(); }

    ClassBodyView *openBody(const QString &className) {
        ClassBodyView *tab = tabs().openClass(className);
        EXPECT_NE(tab, nullptr) << className.toStdString();
        if (tab)
            tab->view()->setFocus();
        return tab;
    }

    // Drags the palette entry onto the insertion point of target in the current tab's
    // diagram and drops it there, as the mouse would.
    void drop(const QString &entry, const commands::InsertionTarget &target) {
        dropPaletteEntry(palette(), *tabs().currentView(), entry,
                         insertionPointOf(*tabs().currentScene(), target));
    }

    template<class T>
    T *field(const QString &name) {
        T *widget = m_window.propertiesDock()->findChild<T *>(name);
        EXPECT_NE(widget, nullptr) << name.toStdString();
        return widget;
    }
    // Types into a field of the properties dock and presses Enter; the dock rebuilds its
    // form after each edit, so the field is looked up each time.
    void type(const QString &fieldName, const QString &text) {
        QLineEdit *edit = field<QLineEdit>(fieldName);
        ASSERT_NE(edit, nullptr);
        edit->selectAll();
        QTest::keyClicks(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    }

    // A class dropped from the palette at target, its new instance renamed and its actual
    // parameters typed, all in the properties dock.
    void placeAction(const QString &cls,
                     const commands::InsertionTarget &target,
                     const QString &instance,
                     const Actuals &actuals) {
        drop(cls, target);
        type(QStringLiteral("instanceEdit"), instance);
        for (const auto &[param, value] : actuals)
            type(QStringLiteral("param_") + param, value);
    }

    // The body of the report's §4.1 composite `assembler`, in its empty body's tab: align,
    // insert, turn, each with the class's five parameters.
    void drawAssemblerBody() {
        using Kind = commands::InsertionTarget::Kind;
        ASSERT_NE(openBody(QStringLiteral("assembler")), nullptr);
        const Actuals five = {{"effecteur1", "effecteur1"},
                              {"objet1", "objet1"},
                              {"effecteur2", "effecteur2"},
                              {"objet2", "objet2"},
                              {"mode", "mode"}};
        placeAction(QStringLiteral("aligner"), {Kind::Body, "assembler:0", 0},
                    QStringLiteral("aligner_objets"), five);
        placeAction(QStringLiteral("inserer"), {Kind::Instruction, "assembler:0", 1},
                    QStringLiteral("inserer_objets"), five);
        placeAction(QStringLiteral("tourner"), {Kind::Instruction, "assembler:0", 2},
                    QStringLiteral("tourner_objets"), five);
    }

    PlanFiles m_files;
    studio::MainWindow m_window;
};

} // namespace yalta::editor::test
