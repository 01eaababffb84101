#include "editor/declarations_dock.h"

#include "editor/declaration_list_page.h"

#include <QTabWidget>

namespace yalta::editor {

using commands::DeclarationKind;

DeclarationsDock::DeclarationsDock(PlanDocument *document, QWidget *parent)
    : QDockWidget(tr("Declarations"), parent)
    , m_tabs(new QTabWidget(this)) {
    setObjectName(QStringLiteral("declarationsDock"));
    m_tabs->addTab(new DeclarationListPage(document, DeclarationKind::Condition, m_tabs),
                   tr("Conditions"));
    m_tabs->addTab(new DeclarationListPage(document, DeclarationKind::Event, m_tabs), tr("Events"));
    m_tabs->addTab(new DeclarationListPage(document, DeclarationKind::Relation, m_tabs),
                   tr("Relations"));
    m_tabs->addTab(new DeclarationListPage(document, DeclarationKind::Instance, m_tabs),
                   tr("Instances"));
    m_tabs->addTab(new DeclarationListPage(document, DeclarationKind::Sync, m_tabs),
                   tr("Sync Graphs"));
    m_tabs->addTab(new DeclarationListPage(document, DeclarationKind::Rule, m_tabs), tr("Rules"));
    const QString tips[] = {tr("Named conditions, for cond and tq"),
                            tr("Events a react can wait for"),
                            tr("Knowledge-base predicates usable in expressions"),
                            tr("The plan's action instances, or a composite class's local ones"),
                            tr("The plan's sync graphs, or a composite class's local ones"),
                            tr("The plan-wide rules, always active")};
    for (int i = 0; i < m_tabs->count(); ++i)
        m_tabs->setTabToolTip(i, tips[i]);
    setWidget(m_tabs);
}

DeclarationListPage *DeclarationsDock::page(DeclarationKind kind) const {
    for (int i = 0; i < m_tabs->count(); ++i) {
        auto *candidate = static_cast<DeclarationListPage *>(m_tabs->widget(i));
        if (candidate->kind() == kind)
            return candidate;
    }
    return nullptr;
}

DeclarationListPage *DeclarationsDock::showPage(DeclarationKind kind) {
    DeclarationListPage *shown = page(kind);
    if (shown)
        m_tabs->setCurrentWidget(shown);
    return shown;
}

} // namespace yalta::editor
