#include "editor/class_body_view.h"

#include "editor/commands/term_scope.h"
#include "editor/diagnostic_badges.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram_view_actions.h"
#include "editor/node_search_box.h"
#include "editor/plan_document.h"

#include <QToolBar>
#include <QVBoxLayout>

namespace yalta::editor {

ClassBodyView::ClassBodyView(PlanDocument *document, const QString &className, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_className(className)
    , m_scene(new diagram::DiagramScene(this))
    , m_view(new diagram::DiagramView(m_scene, this))
    , m_viewActions(new DiagramViewActions(m_scene, m_view, this)) {
    setObjectName(QStringLiteral("classBody_") + className);
    m_viewActions->setExportBaseName(className);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    QToolBar *toolBar = m_viewActions->makeToolBar(this);
    toolBar->addSeparator();
    toolBar->addWidget(new NodeSearchBox(m_document, m_scene, m_view, this));
    layout->addWidget(toolBar);
    layout->addWidget(m_view);
    connect(m_document, &PlanDocument::changed, this, &ClassBodyView::reload);
    reload();
    // After the relayout's connection: the badges go on the items just laid out.
    m_badges = new DiagnosticBadges(m_document, m_scene, this);
}

bool ClassBodyView::hasBody() const {
    const lang::ClassDecl *cls = m_document->program().findClass(m_className.toStdString());
    return cls && cls->kind == lang::ClassKind::Composite && cls->body;
}

void ClassBodyView::reload() {
    if (!m_document->syntaxOk() || !hasBody())
        return;
    const lang::Program &program = m_document->program();
    // Numbered under the class's name, the items carry ids that address this body and no
    // other term.
    const commands::AddressedTerm body(program, m_className.toStdString());
    m_scene->showTerm(*body.root(), program,
                      commands::scopeOwner(program, m_className.toStdString()));
    if (!m_fitted) {
        m_fitted = true;
        m_view->fitToWindow();
    }
}

} // namespace yalta::editor
