#include "editor/text_pane.h"

#include "editor/commands/replace_text_command.h"
#include "editor/large_stack_call.h"
#include "editor/plan_document.h"
#include "editor/text_view.h"
#include "lang/analysis.h"
#include "lang/printer.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

namespace yalta::editor {

TextPane::TextPane(PlanDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_view(new TextView(document, this))
    , m_noticeBar(new QWidget(this))
    , m_noticeLabel(new QLabel(m_noticeBar))
    , m_applyAction(new QAction(tr("&Apply Text"), this))
    , m_revertAction(new QAction(tr("Re&vert Text"), this)) {
    setObjectName(QStringLiteral("textPane"));
    m_applyAction->setObjectName(QStringLiteral("applyTextAction"));
    m_applyAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    m_applyAction->setToolTip(tr("Apply the edited text to the plan (Ctrl+Return)"));
    m_applyAction->setStatusTip(m_applyAction->toolTip());
    m_revertAction->setObjectName(QStringLiteral("revertTextAction"));
    m_revertAction->setToolTip(tr("Drop the text's unapplied edits and show the plan's text"));
    m_revertAction->setStatusTip(m_revertAction->toolTip());

    m_noticeBar->setObjectName(QStringLiteral("textNotice"));
    m_noticeBar->setAutoFillBackground(true);
    m_noticeBar->setBackgroundRole(QPalette::ToolTipBase);
    m_noticeLabel->setForegroundRole(QPalette::ToolTipText);
    m_noticeLabel->setWordWrap(true);
    auto *applyButton = new QToolButton(m_noticeBar);
    applyButton->setDefaultAction(m_applyAction);
    auto *revertButton = new QToolButton(m_noticeBar);
    revertButton->setDefaultAction(m_revertAction);
    auto *noticeLayout = new QHBoxLayout(m_noticeBar);
    noticeLayout->setContentsMargins(6, 3, 3, 3);
    noticeLayout->addWidget(m_noticeLabel, 1);
    noticeLayout->addWidget(applyButton);
    noticeLayout->addWidget(revertButton);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_noticeBar);
    layout->addWidget(m_view, 1);

    connect(m_applyAction, &QAction::triggered, this, &TextPane::apply);
    connect(m_revertAction, &QAction::triggered, this, &TextPane::revert);
    connect(m_view, &TextView::editStateChanged, this, &TextPane::updateState);
    updateState();
}

QString TextPane::notice() const {
    return m_noticeBar->isHidden() ? QString() : m_noticeLabel->text();
}

bool TextPane::apply() {
    std::string text = m_view->toPlainText().toStdString();
    const lang::Analysis analysis = onLargeStack([&text] { return lang::analyze(text); });
    if (lang::hasErrors(analysis.diagnostics)) {
        m_view->showDiagnostics(analysis.diagnostics);
        const auto errors = std::count_if(
            analysis.diagnostics.begin(), analysis.diagnostics.end(),
            [](const lang::Diagnostic &d) { return d.severity == lang::Severity::Error; });
        setNotice(
            (errors == 1 ? tr("1 error in the text") : tr("%1 errors in the text").arg(errors))
            + tr(": the plan is unchanged (hover over an underline to read it)."));
        return false;
    }
    // A text that says what the document says (in other spacing, say) is no edit.
    if (onLargeStack([&analysis] { return lang::print(analysis.program); }) == m_document->text()) {
        m_view->revert();
        return true;
    }
    // The view must follow the document again before the command changes it.
    m_view->revert();
    m_document->undoStack()->push(
        new commands::ReplaceTextCommand(m_document, std::move(text), tr("Apply Text")));
    return true;
}

void TextPane::revert() {
    m_view->revert();
}

void TextPane::updateState() {
    const bool edited = m_view->hasUnappliedEdits();
    m_applyAction->setEnabled(edited);
    m_revertAction->setEnabled(edited);
    if (!edited)
        setNotice({});
    else if (m_view->isBehind())
        setNotice(tr("The plan was changed elsewhere since this text was edited: Apply makes "
                     "this text the plan, Revert shows the plan's text."));
    else
        setNotice(tr("The text has edits not applied to the plan."));
}

void TextPane::setNotice(const QString &text) {
    m_noticeLabel->setText(text);
    m_noticeBar->setVisible(!text.isEmpty());
}

} // namespace yalta::editor
