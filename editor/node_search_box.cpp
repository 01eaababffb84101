#include "editor/node_search_box.h"

#include "editor/commands/term_scope.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "editor/node_search.h"
#include "editor/plan_document.h"

#include <QAction>
#include <algorithm>

namespace yalta::editor {

NodeSearchBox::NodeSearchBox(PlanDocument *document,
                             diagram::DiagramScene *scene,
                             diagram::DiagramView *view,
                             QWidget *owner)
    : QLineEdit(owner)
    , m_document(document)
    , m_scene(scene)
    , m_view(view) {
    setObjectName(QStringLiteral("searchEdit"));
    setPlaceholderText(tr("Find a node…"));
    setClearButtonEnabled(true);
    setMaximumWidth(240);
    setToolTip(tr("Find actions by instance name, class or parameter value, and events "
                  "(Enter selects them)"));
    auto *findAction = new QAction(tr("Find"), this);
    findAction->setShortcuts(QKeySequence::Find);
    findAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(findAction, &QAction::triggered, this, [this] {
        setFocus();
        selectAll();
    });
    owner->addAction(findAction);
    connect(this, &QLineEdit::returnPressed, this, [this] { search(text()); });
}

int NodeSearchBox::search(const QString &query) {
    const std::vector<std::string> found = findNodes(
        m_document->program(), query.trimmed().toStdString(), commands::scopeOf(m_scene->rootId()));
    m_scene->selectIds(found);
    if (!found.empty())
        if (const diagram::NodeItem *first = m_scene->nodeItem(found.front())) {
            // At fit-all the node is a dot, or a box without its name (the names are
            // drawn from a zoom of about 1): come close enough to read it.
            m_view->setZoom(std::max(m_view->zoom(), 1.0));
            m_view->centerOn(first->box().rect.center());
        }
    return static_cast<int>(found.size());
}

} // namespace yalta::editor
