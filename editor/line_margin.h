#pragma once

#include <QWidget>

namespace yalta::editor {

class TextView;

// The text view's left margin: the line numbers and, beside each line that carries a
// diagnostic, a red (error) or amber (warning) disc whose tooltip is that line's
// messages. A child of its TextView, which sizes it, scrolls it with the text and paints
// it from its visible blocks (TextView::paintMargin); the margin only forwards its paint
// and tooltip events.
class LineMargin : public QWidget {
    Q_OBJECT

public:
    explicit LineMargin(TextView *view);

    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;
    bool event(QEvent *event) override;

private:
    TextView *m_view;
};

} // namespace yalta::editor
