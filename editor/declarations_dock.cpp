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
    setWidget(m_tabs);
}

DeclarationListPage *DeclarationsDock::page(DeclarationKind kind) const {
    const int index = kind == DeclarationKind::Condition  ? 0
                      : kind == DeclarationKind::Event    ? 1
                      : kind == DeclarationKind::Relation ? 2
                      : kind == DeclarationKind::Instance ? 3
                                                          : -1;
    return index < 0 ? nullptr : static_cast<DeclarationListPage *>(m_tabs->widget(index));
}

DeclarationListPage *DeclarationsDock::showPage(DeclarationKind kind) {
    DeclarationListPage *shown = page(kind);
    if (shown)
        m_tabs->setCurrentWidget(shown);
    return shown;
}

} // namespace yalta::editor
