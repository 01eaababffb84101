#include "monitor/online_edit.h"

#include "editor/commands/replace_text_command.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/plan_document.h"
#include "exec/plan_diff.h"
#include "lang/printer.h"
#include "monitor/run_session.h"
#include "monitor/status_overlay.h"

#include <QUndoStack>

namespace yalta::monitor {

namespace {

constexpr double kLockedOpacity = 0.35;

} // namespace

OnlineEdit::OnlineEdit(RunSession *session,
                       editor::PlanDocument *document,
                       editor::diagram::DiagramScene *scene,
                       StatusOverlay *overlay,
                       QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_document(document)
    , m_scene(scene)
    , m_overlay(overlay) {
    // After the diagram pane's own connection: the scene has been laid out again.
    connect(m_document, &editor::PlanDocument::changed, this, [this] {
        if (m_active)
            showLocks();
    });
}

void OnlineEdit::begin() {
    if (m_active)
        return;
    m_session->clock().pause();
    m_active = true;
    showLocks();
    emit activeChanged(true);
}

void OnlineEdit::showLocks() {
    m_overlay->showAll();
    for (editor::diagram::NodeItem *item : m_scene->nodeItems())
        item->setOpacity(m_session->nodeStatus(item->nodeId()) == exec::NodeStatus::Pending
                             ? 1.0
                             : kLockedOpacity);
}

Result<std::string> OnlineEdit::apply() {
    if (!m_active)
        return Result<std::string>::failure("the running plan is not being edited");
    if (!m_document->syntaxOk() || m_document->errorCount() > 0)
        return Result<std::string>::failure("the edited plan has errors: fix them first");
    Result<std::optional<exec::PlanEdit>> edit =
        exec::planEditBetween(m_session->program(), m_document->program());
    if (!edit)
        return Result<std::string>::failure(edit.error());
    if (!edit.value()) {
        finish();
        return Result<std::string>::success("nothing changed");
    }
    const exec::EditVerdict verdict = m_session->applyEdit(*edit.value());
    if (!verdict.accepted)
        return Result<std::string>::failure(verdict.reason);
    finish();
    return Result<std::string>::success("node " + edit.value()->nodeId + " replaced");
}

void OnlineEdit::cancel() {
    if (!m_active)
        return;
    // The document shows the plan that runs again, one undoable step like the edits.
    const Result<std::optional<exec::PlanEdit>> edited =
        exec::planEditBetween(m_session->program(), m_document->program());
    if (!edited || edited.value())
        m_document->undoStack()->push(new editor::commands::ReplaceTextCommand(
            m_document, lang::print(m_session->program()), tr("Cancel the running plan's edit")));
    finish();
}

void OnlineEdit::finish() {
    m_active = false;
    for (editor::diagram::NodeItem *item : m_scene->nodeItems())
        item->setOpacity(1.0);
    m_overlay->showAll();
    emit activeChanged(false);
}

} // namespace yalta::monitor
