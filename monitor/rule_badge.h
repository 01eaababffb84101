#pragma once

#include <QGraphicsItem>
#include <QString>
#include <QStringList>

namespace yalta::monitor {

// The rules active on a running action, drawn on its node's top right corner (gui.md §3):
// a tag with their count; its tooltip lists each rule and its `when`. A rule that fired
// turns the tag red and is named in the tooltip with its time, until the action ends
// (the badge goes with it). A child of the node's item, so it moves and dies with it.
class RuleBadge : public QGraphicsItem {
public:
    enum { Type = UserType + 40 };

    RuleBadge(QStringList rules, QGraphicsItem *node);

    int count() const { return static_cast<int>(m_rules.size()); }
    const QStringList &rules() const { return m_rules; } // "NAME: (when ...)"
    const QStringList &fired() const { return m_fired; } // the names, in firing order
    void fire(const QString &rule, double time);

    int type() const override { return Type; }
    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    void updateToolTip();

    QStringList m_rules;
    QStringList m_fired;
    QStringList m_firedAt; // "NAME at T s"
};

} // namespace yalta::monitor
