#include "editor/diagram/node_item.h"

#include "editor/diagram/arrow_head.h"
#include "editor/diagram/diagram_style.h"

#include <QPainter>
#include <QPolygonF>
#include <QStyleOptionGraphicsItem>
#include <cmath>

namespace yalta::editor::diagram {

namespace {

// Below these scales (scene unit → device pixels) a box is too small to read: text,
// then shapes and icons, are left out.
constexpr double kTextDetail = 0.45;
constexpr double kShapeDetail = 0.2;

constexpr double kRadius = 6;

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

bool isAction(BoxShape shape) {
    return shape == BoxShape::Atomic || shape == BoxShape::Continuous
           || shape == BoxShape::Composite;
}

} // namespace

NodeItem::NodeItem(NodeBox box, const DiagramStyle &style)
    : m_box(std::move(box))
    , m_style(style) {
    setFlag(ItemIsSelectable);
    describe();
}

void NodeItem::setBox(const NodeBox &box) {
    if (box == m_box)
        return;
    if (box.drawsAs(m_box)) {
        m_box = box; // the same drawing: no geometry change, no repaint
        return;
    }
    prepareGeometryChange();
    m_box = box;
    describe();
    update();
}

void NodeItem::describe() {
    setZValue(m_box.depth);
}

QString NodeItem::toolTipText() const {
    if (m_box.subtitle.empty())
        return qs(m_box.id);
    return qs(m_box.title + " : " + m_box.subtitle + "  (" + m_box.id + ")");
}

void NodeItem::setStatus(std::optional<exec::NodeStatus> status) {
    if (status == m_status)
        return;
    m_status = status;
    update();
}

void NodeItem::setPulse(bool wide) {
    if (wide == m_pulse)
        return;
    m_pulse = wide;
    update();
}

void NodeItem::setIteration(int iteration) {
    if (iteration == m_iteration)
        return;
    m_iteration = iteration;
    update();
}

QRectF NodeItem::boundingRect() const {
    // Room for the selection outline and thick status borders drawn on the rect's edge.
    return m_box.rect.adjusted(-3, -3, 3, 3);
}

bool NodeItem::isFar(double levelOfDetail) {
    return levelOfDetail < kShapeDetail;
}

// Far out: one block per leaf and per bar, no pens, no text.
void NodeItem::paintFar(QPainter *painter, bool selected) const {
    if (isAction(m_box.shape) || m_box.shape == BoxShape::React)
        painter->fillRect(m_box.rect, m_status ? m_style.border(m_status) : m_style.connector());
    for (const QRectF &bar : m_box.bars)
        painter->fillRect(bar, m_style.ink());
    if (selected) {
        // An outline a pixel wide whatever the zoom: a selected construct must not hide
        // what it holds.
        painter->setPen(QPen(m_style.selection(), 0));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(m_box.rect);
    }
}

void NodeItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *) {
    const double lod =
        QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    if (lod < kShapeDetail) {
        paintFar(painter, option->state & QStyle::State_Selected);
        return;
    }
    const bool detailed = lod >= kTextDetail;
    painter->setRenderHint(QPainter::Antialiasing, detailed);
    paintConnectors(painter, detailed);
    switch (m_box.shape) {
    case BoxShape::Atomic:
    case BoxShape::Continuous:
    case BoxShape::Composite:
        paintAction(painter, detailed, detailed);
        break;
    case BoxShape::React:
        paintReact(painter, detailed);
        break;
    case BoxShape::Nothing:
        paintNothing(painter, detailed);
        break;
    default:
        paintConstruct(painter, detailed);
        break;
    }
    if (detailed)
        paintCaptions(painter);
    if (option->state & QStyle::State_Selected)
        paintSelection(painter);
}

void NodeItem::paintConnectors(QPainter *painter, bool detailed) const {
    if (m_box.connectors.empty())
        return;
    const QColor colour = m_box.shape == BoxShape::Tq ? m_style.loopInk() : m_style.connector();
    painter->setPen(QPen(colour, m_box.shape == BoxShape::Tq ? 1.6 : 1.3));
    painter->setBrush(colour);
    for (const Connector &connector : m_box.connectors) {
        painter->drawPolyline(connector.points.data(), static_cast<int>(connector.points.size()));
        if (detailed && connector.arrowHead && connector.points.size() >= 2)
            drawArrowHead(painter, connector.points[connector.points.size() - 2],
                          connector.points.back());
    }
}

void NodeItem::paintCaptions(QPainter *painter) const {
    painter->setFont(m_style.font(TextRole::Caption));
    for (const Caption &caption : m_box.captions) {
        switch (caption.role) {
        case CaptionRole::Construct:
            painter->setPen(m_box.shape == BoxShape::Alt ? m_style.choiceInk()
                                                         : m_style.mutedInk());
            painter->drawText(caption.rect, Qt::AlignLeft | Qt::AlignVCenter, qs(caption.text));
            break;
        case CaptionRole::Guard: {
            const QColor ink = m_box.shape == BoxShape::Tq ? m_style.loopInk() : m_style.guardInk();
            painter->setPen(Qt::NoPen);
            painter->setBrush(m_style.guardFill());
            painter->drawRoundedRect(caption.rect, 4, 4);
            painter->setPen(ink);
            painter->drawText(caption.rect, Qt::AlignCenter, qs(caption.text));
            break;
        }
        case CaptionRole::BranchNumber: {
            const double side = caption.rect.height();
            const QRectF disc(caption.rect.center().x() - side / 2, caption.rect.top(), side, side);
            painter->setPen(QPen(m_style.choiceInk(), 1.2));
            painter->setBrush(m_style.discFill());
            painter->drawEllipse(disc);
            painter->setPen(m_style.choiceInk());
            painter->drawText(disc, Qt::AlignCenter, qs(caption.text));
            break;
        }
        }
    }
}

void NodeItem::paintAction(QPainter *painter, bool detailed, bool icons) const {
    const QRectF rect = m_box.rect;
    const QColor border = m_style.border(m_status);
    const bool running = m_status == exec::NodeStatus::Running;
    const bool trapped = m_status == exec::NodeStatus::Trapped;
    const double width = running && m_pulse ? 4.0 : running || trapped ? 2.6 : 1.4;
    painter->setBrush(m_style.fill(m_status));
    painter->setPen(QPen(border, width));
    painter->drawRoundedRect(rect, kRadius, kRadius);
    if (m_box.shape == BoxShape::Composite) {
        // Composite: a double border, a box holding a plan.
        painter->setBrush(Qt::NoBrush);
        painter->drawRoundedRect(rect.adjusted(3.5, 3.5, -3.5, -3.5), kRadius - 2, kRadius - 2);
    } else if (m_box.shape == BoxShape::Continuous) {
        // Continuous: a hatched band down the left side, an action that lasts until stopped.
        const QRectF band(rect.left() + 1, rect.top() + 1, 7, rect.height() - 2);
        painter->fillRect(band, QBrush(border, Qt::BDiagPattern));
        painter->setPen(QPen(border, 1.0));
        painter->drawLine(band.topRight(), band.bottomRight());
    }
    if (!detailed)
        return;
    const double left = rect.left() + 10 + (m_box.shape == BoxShape::Continuous ? 4 : 0);
    if (icons) {
        const double dpr = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
        const QPixmap icon = m_style.icon(m_box.icon, static_cast<int>(std::ceil(24 * dpr)));
        if (!icon.isNull())
            painter->drawPixmap(QRectF(left, rect.center().y() - 12, 24, 24), icon,
                                QRectF(icon.rect()));
    }
    const QRectF text(left + 32, rect.top() + 6, rect.right() - left - 36, rect.height() - 12);
    painter->setPen(m_style.ink());
    painter->setFont(m_style.font(TextRole::Title));
    painter->drawText(text, Qt::AlignLeft | Qt::AlignTop, qs(m_box.title));
    painter->setPen(m_style.mutedInk());
    painter->setFont(m_style.font(TextRole::Subtitle));
    painter->drawText(text, Qt::AlignLeft | Qt::AlignBottom, qs(m_box.subtitle));
}

void NodeItem::paintReact(QPainter *painter, bool detailed) const {
    // An event box: a tag shape pointing into the flow from the left.
    const QRectF r = m_box.rect;
    const double notch = r.height() / 2;
    const QPointF shape[5] = {QPointF(r.left() + notch, r.top()), r.topRight(), r.bottomRight(),
                              QPointF(r.left() + notch, r.bottom()),
                              QPointF(r.left(), r.center().y())};
    painter->setBrush(m_status ? m_style.fill(m_status) : m_style.eventFill());
    painter->setPen(QPen(m_style.border(m_status), 1.4));
    painter->drawPolygon(shape, 5);
    if (!detailed)
        return;
    const QPixmap icon = m_style.icon(m_box.icon, 20);
    if (!icon.isNull())
        painter->drawPixmap(QRectF(r.left() + notch, r.center().y() - 10, 20, 20), icon,
                            QRectF(icon.rect()));
    const QRectF text(r.left() + notch + 26, r.top(), r.width() - notch - 30, r.height());
    painter->setPen(m_style.ink());
    painter->setFont(m_style.font(TextRole::Title));
    painter->drawText(text, Qt::AlignLeft | Qt::AlignVCenter, qs(m_box.title));
}

void NodeItem::paintNothing(QPainter *painter, bool detailed) const {
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(m_style.mutedInk(), 1.0, Qt::DotLine));
    painter->drawRoundedRect(m_box.rect, m_box.rect.height() / 2, m_box.rect.height() / 2);
    if (!detailed)
        return;
    painter->setPen(m_style.mutedInk());
    painter->setFont(m_style.font(TextRole::Caption));
    painter->drawText(m_box.rect, Qt::AlignCenter, qs(m_box.title));
}

void NodeItem::paintConstruct(QPainter *painter, bool detailed) const {
    if (m_box.shape == BoxShape::Tq) {
        painter->setBrush(Qt::NoBrush);
        painter->setPen(QPen(m_status ? m_style.border(m_status) : m_style.loopInk(), 1.2));
        painter->drawRoundedRect(m_box.rect, kRadius, kRadius);
        if (detailed && m_iteration > 0) {
            painter->setFont(m_style.font(TextRole::Caption));
            // Bottom left: the loop-back arrow runs along the right side.
            painter->drawText(m_box.rect.adjusted(8, 0, 0, -2), Qt::AlignLeft | Qt::AlignBottom,
                              QStringLiteral("×%1").arg(m_iteration));
        }
    } else if (m_status && m_box.shape != BoxShape::Seq) {
        painter->setBrush(Qt::NoBrush);
        painter->setPen(QPen(m_style.border(*m_status), 1.0, Qt::DashLine));
        painter->drawRoundedRect(m_box.rect, kRadius, kRadius);
    }
    painter->setPen(Qt::NoPen);
    painter->setBrush(m_style.ink());
    for (const QRectF &bar : m_box.bars)
        painter->drawRect(bar);
    for (const QRectF &marker : m_box.markers) {
        if (m_box.shape == BoxShape::Cond) {
            // A decision diamond.
            const QPointF c = marker.center();
            const QPointF diamond[4] = {
                QPointF(c.x(), marker.top()), QPointF(marker.right(), c.y()),
                QPointF(c.x(), marker.bottom()), QPointF(marker.left(), c.y())};
            painter->setPen(QPen(m_style.guardInk(), 1.4));
            painter->setBrush(m_style.decisionFill());
            painter->drawPolygon(diamond, 4);
        } else {
            // The operator's choice: a disc with a question mark.
            painter->setPen(QPen(m_style.choiceInk(), 1.4));
            painter->setBrush(m_style.choiceFill());
            painter->drawEllipse(marker);
            if (detailed) {
                painter->setFont(m_style.font(TextRole::Title));
                painter->setPen(m_style.choiceInk());
                painter->drawText(marker, Qt::AlignCenter, QStringLiteral("?"));
            }
        }
    }
}

void NodeItem::paintSelection(QPainter *painter) const {
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(m_style.selection(), 2.0, Qt::DashLine));
    painter->drawRoundedRect(m_box.rect.adjusted(-2, -2, 2, 2), kRadius + 2, kRadius + 2);
}

} // namespace yalta::editor::diagram
