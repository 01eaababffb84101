#pragma once

#include <QGraphicsObject>
#include <QString>

namespace yalta::monitor {

// A button drawn on the diagram (gui.md §3, on-diagram operator controls): a small
// rounded box with a word, that emits clicked() when pressed and released over it. A
// child of the node's item it acts on, placed in scene coordinates like node items are.
class ControlButtonItem : public QGraphicsObject {
    Q_OBJECT

public:
    static constexpr double kHeight = 18.0;

    ControlButtonItem(const QString &name,
                      const QString &text,
                      const QString &tip,
                      QGraphicsItem *parent);

    const QString &name() const { return m_name; }
    const QString &text() const { return m_text; }
    double width() const { return m_width; }
    void setEnabledLook(bool enabled);

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

signals:
    void pressed();
    void clicked();

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent *event) override;

private:
    QString m_name;
    QString m_text;
    double m_width;
    bool m_pressed = false;
};

} // namespace yalta::monitor
