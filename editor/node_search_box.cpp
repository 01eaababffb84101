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

namespace {

// Pixels a found box needs on screen for its name to be read.
constexpr double kReadableWidth = 60.0;

} // namespace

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
            // On a large plan at fit-all the node is a dot: come close enough to read it.
            if (first->box().rect.width() * m_view->zoom() < kReadableWidth)
                m_view->setZoom(std::max(m_view->zoom(), 1.0));
            m_view->centerOn(first->box().rect.center());
        }
    return static_cast<int>(found.size());
}

} // namespace yalta::editor
