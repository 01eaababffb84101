#pragma once

#include <QGraphicsItem>
#include <string>

namespace yalta::editor {

// A disc on the top right corner of a node's box saying that the checker found something
// there: red with `!` when one finding at least is an error, amber otherwise; its tooltip
// lists the messages. Made and owned by DiagnosticBadges, drawn above the node items.
class DiagnosticBadgeItem : public QGraphicsItem {
public:
    enum { Type = UserType + 3 };

    DiagnosticBadgeItem(std::string nodeId, bool error, const QString &messages);

    const std::string &nodeId() const { return m_nodeId; }
    bool isError() const { return m_error; }
    // Puts the badge on the corner of this box.
    void placeOn(const QRectF &box);

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    std::string m_nodeId;
    bool m_error;
};

} // namespace yalta::editor
