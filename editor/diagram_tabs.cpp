#include "editor/diagram_tabs.h"

#include "editor/class_body_view.h"
#include "editor/commands/term_scope.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/diagram_pane.h"
#include "editor/plan_document.h"

#include <QGraphicsItem>
#include <QMouseEvent>
#include <QTabBar>

namespace yalta::editor {

DiagramTabs::DiagramTabs(PlanDocument *document, DiagramPane *planPane, QWidget *parent)
    : QTabWidget(parent)
    , m_document(document)
    , m_planPane(planPane) {
    setObjectName(QStringLiteral("diagramTabs"));
    setDocumentMode(true);
    setTabsClosable(true);
    addTab(planPane, tr("Plan"));
    // The plan's tab stays.
    tabBar()->setTabButton(0, QTabBar::RightSide, nullptr);
    tabBar()->setTabButton(0, QTabBar::LeftSide, nullptr);
    watch(planPane->view());
    connect(this, &QTabWidget::tabCloseRequested, this, [this](int index) {
        if (index > 0) {
            QWidget *tab = widget(index);
            removeTab(index);
            tab->deleteLater();
        }
    });
    connect(m_document, &PlanDocument::changed, this, &DiagramTabs::closeStaleTabs);
    connect(this, &QTabWidget::currentChanged, this,
            [this] { emit currentDiagramChanged(currentScene(), currentView()); });
}

diagram::DiagramScene *DiagramTabs::currentScene() const {
    if (auto *tab = qobject_cast<ClassBodyView *>(currentWidget()))
        return tab->scene();
    return m_planPane->scene();
}

diagram::DiagramView *DiagramTabs::currentView() const {
    if (auto *tab = qobject_cast<ClassBodyView *>(currentWidget()))
        return tab->view();
    return m_planPane->view();
}

ClassBodyView *DiagramTabs::classTab(const QString &className) const {
    for (int i = 1; i < count(); ++i)
        if (auto *tab = qobject_cast<ClassBodyView *>(widget(i));
            tab && tab->className() == className)
            return tab;
    return nullptr;
}

ClassBodyView *DiagramTabs::openClass(const QString &className) {
    ClassBodyView *tab = classTab(className);
    if (!tab) {
        tab = new ClassBodyView(m_document, className, this);
        if (!tab->hasBody()) {
            delete tab;
            return nullptr;
        }
        watch(tab->view());
        emit classTabOpened(tab);
        addTab(tab, className);
        setTabToolTip(indexOf(tab), tr("The body of the composite class %1").arg(className));
    }
    setCurrentWidget(tab);
    return tab;
}

QString DiagramTabs::compositeClassOf(const std::string &nodeId) const {
    const lang::Node *node = m_document->findNode(nodeId);
    if (!node || node->kind != lang::NodeKind::Act)
        return {};
    const lang::Program &program = m_document->program();
    // A body's own instances hide the plan's, as in the checker.
    const lang::ActionDecl *action =
        commands::findInstance(program, commands::scopeOf(nodeId), node->name.text);
    if (!action)
        action = program.findAction(node->name.text);
    const lang::ClassDecl *cls = action ? program.findClass(action->className.text) : nullptr;
    if (!cls || cls->kind != lang::ClassKind::Composite)
        return {};
    return QString::fromStdString(cls->name.text);
}

void DiagramTabs::watch(QGraphicsView *view) {
    view->viewport()->installEventFilter(this);
}

bool DiagramTabs::eventFilter(QObject *watched, QEvent *event) {
    if (event->type() == QEvent::MouseButtonDblClick) {
        auto *view = qobject_cast<QGraphicsView *>(watched->parent());
        const auto *mouse = static_cast<QMouseEvent *>(event);
        for (QGraphicsItem *item = view ? view->itemAt(mouse->position().toPoint()) : nullptr; item;
             item = item->parentItem()) {
            if (item->type() != diagram::NodeItem::Type)
                continue;
            const QString cls = compositeClassOf(static_cast<diagram::NodeItem *>(item)->nodeId());
            if (!cls.isEmpty() && openClass(cls))
                return true;
            break;
        }
    }
    return QTabWidget::eventFilter(watched, event);
}

void DiagramTabs::closeStaleTabs() {
    for (int i = count() - 1; i > 0; --i)
        if (auto *tab = qobject_cast<ClassBodyView *>(widget(i)); tab && !tab->hasBody()) {
            removeTab(i);
            tab->deleteLater();
        }
}

} // namespace yalta::editor
