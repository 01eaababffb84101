#include "editor/line_margin.h"

#include "editor/text_view.h"

#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

namespace yalta::editor {

LineMargin::LineMargin(TextView *view)
    : QWidget(view)
    , m_view(view) {
    setObjectName(QStringLiteral("lineMargin"));
}

QSize LineMargin::sizeHint() const {
    return {m_view->marginWidth(), 0};
}

void LineMargin::paintEvent(QPaintEvent *event) {
    QPainter painter(this);
    m_view->paintMargin(painter, event->rect());
}

bool LineMargin::event(QEvent *event) {
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        const QString text = m_view->diagnosticsOnLine(m_view->lineAt(help->pos().y()));
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace yalta::editor
