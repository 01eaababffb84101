#include "monitor/world_canvas.h"

#include "kb/knowledge_base.h"
#include "monitor/run_session.h"
#include "monitor/value_texts.h"
#include "world/world.h"

#include <QHelpEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace yalta::monitor {

namespace {

constexpr double kMargin = 8.0;  // px around each view
constexpr double kTitle = 16.0;  // px for a view's title
constexpr double kMinSpan = 0.4; // m: a lone body still gets some room around it

std::optional<double> numberAt(const kb::KnowledgeBase &kb, const std::string &path) {
    std::optional<expr::Value> v = kb.read(path);
    if (v && std::holds_alternative<double>(*v))
        return std::get<double>(*v);
    return std::nullopt;
}

} // namespace

WorldCanvas::WorldCanvas(RunSession *session, QWidget *parent)
    : QWidget(parent)
    , m_session(session) {
    setToolTip(tr("The workcell from above (x-y) and from the side (x-z): effectors with their "
                  "reach, bodies, grasp links and safety distances"));
    setMinimumSize(200, 120);
    m_repaint.setSingleShot(true);
    m_repaint.setInterval(kRepaintMs);
    connect(&m_repaint, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    auto mark = [this] {
        if (!m_repaint.isActive())
            m_repaint.start();
    };
    connect(session, &RunSession::kbEdited, this, mark);
    connect(session, &RunSession::stateChanged, this, mark);
}

std::vector<WorldCanvas::Body> WorldCanvas::bodies() const {
    const kb::KnowledgeBase &kb = m_session->kb();
    world::World &world = m_session->world();
    std::vector<Body> out;
    for (const std::string &name : kb.objectNames()) {
        std::optional<expr::Value> at = kb.read(name + ".position");
        if (!at || !std::holds_alternative<expr::Vec3>(*at))
            continue; // a container without a place (the cell) is the tree's, not the map's
        Body b;
        b.name = name;
        b.position = std::get<expr::Vec3>(*at);
        b.effector = kb.read(name + ".effector") == std::optional<expr::Value>(true);
        b.safety = numberAt(kb, name + ".safety").value_or(0.0);
        if (b.effector) {
            b.holding = world.holding(name);
            b.reach = numberAt(kb, name + ".reach").value_or(0.0);
            if (std::optional<Eigen::Vector3d> base = world.base(name))
                b.base = expr::Vec3{base->x(), base->y(), base->z()};
            else
                b.base = b.position;
        }
        out.push_back(std::move(b));
    }
    return out;
}

void WorldCanvas::layoutViews() {
    const std::vector<Body> all = bodies();
    if (!all.empty()) {
        m_minX = m_minY = m_minZ = std::numeric_limits<double>::infinity();
        m_maxX = m_maxY = m_maxZ = -std::numeric_limits<double>::infinity();
        auto include = [this](const expr::Vec3 &p) {
            m_minX = std::min(m_minX, p.x), m_maxX = std::max(m_maxX, p.x);
            m_minY = std::min(m_minY, p.y), m_maxY = std::max(m_maxY, p.y);
            m_minZ = std::min(m_minZ, p.z), m_maxZ = std::max(m_maxZ, p.z);
        };
        // The bases too: they do not move, so the scale stays put while the arms do.
        for (const Body &b : all) {
            include(b.position);
            if (b.base)
                include(*b.base);
        }
    }
    // Room around the bodies for their labels; reach circles beyond it are clipped.
    auto pad = [](double &lo, double &hi) {
        const double span = std::max(hi - lo, kMinSpan);
        const double mid = (lo + hi) / 2;
        lo = mid - span * 0.65;
        hi = mid + span * 0.65;
    };
    pad(m_minX, m_maxX);
    pad(m_minY, m_maxY);
    pad(m_minZ, m_maxZ);
    const QRectF area = QRectF(rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
    const bool sideBySide = area.width() >= area.height() * 1.2;
    if (sideBySide) {
        const double w = (area.width() - kMargin) / 2;
        m_top = QRectF(area.left(), area.top() + kTitle, w, area.height() - kTitle);
        m_side = QRectF(area.left() + w + kMargin, area.top() + kTitle, w, area.height() - kTitle);
    } else {
        const double h = (area.height() - kMargin) / 2 - kTitle;
        m_top = QRectF(area.left(), area.top() + kTitle, area.width(), h);
        m_side = QRectF(area.left(), m_top.bottom() + kMargin + kTitle, area.width(), h);
    }
    const double spanX = m_maxX - m_minX;
    m_scale =
        std::max(1.0, std::min({m_top.width() / spanX, m_top.height() / (m_maxY - m_minY),
                                m_side.width() / spanX, m_side.height() / (m_maxZ - m_minZ)}));
}

QPointF WorldCanvas::project(const expr::Vec3 &p, bool top) const {
    const QRectF &r = top ? m_top : m_side;
    // Centred in its view; up on the screen is +y from above and +z from the side.
    const double midX = (m_minX + m_maxX) / 2;
    const double midV = top ? (m_minY + m_maxY) / 2 : (m_minZ + m_maxZ) / 2;
    const double v = top ? p.y : p.z;
    return {r.center().x() + (p.x - midX) * m_scale, r.center().y() - (v - midV) * m_scale};
}

QPointF WorldCanvas::topPoint(const expr::Vec3 &p) const {
    return project(p, true);
}

QPointF WorldCanvas::sidePoint(const expr::Vec3 &p) const {
    return project(p, false);
}

void WorldCanvas::resizeEvent(QResizeEvent *event) {
    QWidget::resizeEvent(event);
    update();
}

void WorldCanvas::paintEvent(QPaintEvent *) {
    layoutViews();
    const std::vector<Body> all = bodies();
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().base());
    paintView(painter, all, true, m_top);
    paintView(painter, all, false, m_side);
}

void WorldCanvas::paintView(QPainter &painter,
                            const std::vector<Body> &all,
                            bool top,
                            const QRectF &view) const {
    const QPalette &pal = palette();
    painter.setPen(pal.color(QPalette::Text));
    painter.drawText(QRectF(view.left(), view.top() - kTitle, view.width(), kTitle),
                     Qt::AlignLeft | Qt::AlignVCenter,
                     top ? tr("From above (x-y)") : tr("From the side (x-z)"));
    painter.setPen(QPen(pal.color(QPalette::Mid), 1));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(view);
    painter.save();
    painter.setClipRect(view);

    // The axes through the origin, when it is in view.
    const QPointF origin = project({0, 0, 0}, top);
    painter.setPen(QPen(pal.color(QPalette::Midlight), 1, Qt::DotLine));
    painter.drawLine(QPointF(view.left(), origin.y()), QPointF(view.right(), origin.y()));
    painter.drawLine(QPointF(origin.x(), view.top()), QPointF(origin.x(), view.bottom()));

    std::map<std::string, QPointF> at;
    for (const Body &b : all)
        at[b.name] = project(b.position, top);

    for (const Body &b : all) {
        if (b.effector && b.base && b.reach > 0) {
            painter.setPen(QPen(QColor(70, 110, 200, 140), 1, Qt::DashLine));
            painter.setBrush(Qt::NoBrush);
            const double r = b.reach * m_scale;
            painter.drawEllipse(project(*b.base, top), r, r);
        }
        if (b.safety > 0) {
            painter.setPen(QPen(QColor(200, 40, 40, 170), 1, Qt::DashDotLine));
            painter.setBrush(QColor(200, 40, 40, 25));
            const double r = b.safety * m_scale;
            painter.drawEllipse(at[b.name], r, r);
        }
    }
    for (const Body &b : all)
        if (!b.holding.empty() && at.count(b.holding)) {
            painter.setPen(QPen(QColor(230, 130, 20), 2.5));
            painter.drawLine(at[b.name], at[b.holding]);
        }
    std::set<std::string> held;
    for (const Body &b : all)
        if (!b.holding.empty())
            held.insert(b.holding);
    // Effectors last: an arm holding a part at the meeting place stays visible on top.
    std::vector<const Body *> order;
    for (const Body &b : all)
        if (!b.effector)
            order.push_back(&b);
    for (const Body &b : all)
        if (b.effector)
            order.push_back(&b);
    for (const Body *body : order) {
        const Body &b = *body;
        const QPointF p = at[b.name];
        if (b.effector) {
            painter.setPen(QPen(QColor(30, 60, 140), 1.5));
            painter.setBrush(QColor(70, 110, 200));
            painter.drawEllipse(p, 6, 6);
        } else {
            painter.setPen(QPen(pal.color(QPalette::Dark), 1));
            painter.setBrush(held.count(b.name) ? QColor(240, 160, 40) : QColor(120, 170, 120));
            painter.drawRect(QRectF(p.x() - 4, p.y() - 4, 8, 8));
        }
    }
    // Labels last.
    painter.setPen(pal.color(QPalette::Text));
    for (const Label &label : labels(all, top))
        painter.drawText(label.box, Qt::AlignLeft | Qt::AlignVCenter, label.text);
    painter.restore();
}

QRectF WorldCanvas::markRect(const Body &body, bool top) const {
    const QPointF p = project(body.position, top);
    const double half = body.effector ? 7.0 : 5.0; // the disc or square, and its pen
    return QRectF(p.x() - half, p.y() - half, 2 * half, 2 * half);
}

// Each label tries the places about its mark in turn (above right first, as maps do) and
// takes the first inside the view that covers no mark and no label placed before it; with
// no such place, the one that covers the least, kept inside the view. Bodies drawn at one
// point (two arms seen from the side) share one label.
std::vector<WorldCanvas::Label> WorldCanvas::labels(const std::vector<Body> &all, bool top) const {
    const QRectF view = top ? m_top : m_side;
    const QFontMetricsF metrics(font());
    std::vector<QRectF> marks;
    std::vector<std::pair<QRectF, QStringList>> groups;
    // Effectors first: where an arm holds a part, the label names the arm first.
    std::vector<const Body *> order;
    for (const Body &b : all)
        if (b.effector)
            order.push_back(&b);
    for (const Body &b : all)
        if (!b.effector)
            order.push_back(&b);
    for (const Body *body : order) {
        const QRectF mark = markRect(*body, top);
        marks.push_back(mark);
        auto same = std::find_if(groups.begin(), groups.end(), [&](const auto &g) {
            return QLineF(g.first.center(), mark.center()).length() < 4.0;
        });
        if (same == groups.end())
            groups.push_back({mark, {QString::fromStdString(body->name)}});
        else {
            same->first |= mark;
            same->second << QString::fromStdString(body->name);
        }
    }
    std::vector<Label> placed;
    for (const auto &[mark, names] : groups) {
        QString text = names.join(QStringLiteral(", "));
        QSizeF size(metrics.horizontalAdvance(text) + 2, metrics.height());
        if (size.width() > view.width() / 2 && names.size() > 1) {
            // Too wide for the view beside its mark: one name a line.
            text = names.join(QLatin1Char('\n'));
            double widest = 0;
            for (const QString &name : names)
                widest = std::max(widest, metrics.horizontalAdvance(name));
            size = QSizeF(widest + 2, metrics.lineSpacing() * names.size());
        }
        const double gap = 2;
        const QPointF c = mark.center();
        const QRectF places[] = {
            QRectF(QPointF(mark.right() + gap, mark.top() - size.height() + 4), size),
            QRectF(QPointF(mark.left() - gap - size.width(), mark.top() - size.height() + 4), size),
            QRectF(QPointF(mark.right() + gap, mark.bottom() - 4), size),
            QRectF(QPointF(mark.left() - gap - size.width(), mark.bottom() - 4), size),
            QRectF(QPointF(mark.right() + gap, c.y() - size.height() / 2), size),
            QRectF(QPointF(mark.left() - gap - size.width(), c.y() - size.height() / 2), size),
            QRectF(QPointF(c.x() - size.width() / 2, mark.top() - gap - size.height()), size),
            QRectF(QPointF(c.x() - size.width() / 2, mark.bottom() + gap), size),
        };
        auto inside = [&](QRectF box) {
            // Wider than the view: its start stays in sight.
            box.moveLeft(std::max(view.left(), std::min(box.left(), view.right() - box.width())));
            box.moveTop(std::max(view.top(), std::min(box.top(), view.bottom() - box.height())));
            return box;
        };
        auto covered = [&](const QRectF &box) {
            int count = 0;
            for (const QRectF &m : marks)
                count += box.intersects(m) ? 2 : 0; // a mark hidden is worse than a label
            for (const Label &other : placed)
                count += box.intersects(other.box) ? 1 : 0;
            return count;
        };
        QRectF best;
        int least = std::numeric_limits<int>::max();
        for (const QRectF &place : places) {
            const QRectF box = inside(place);
            const int count = covered(box) + (box == place ? 0 : 1);
            if (count < least) {
                least = count;
                best = box;
            }
            if (count == 0)
                break;
        }
        placed.push_back({text, best});
    }
    return placed;
}

QString WorldCanvas::toolTipAt(const QPointF &point) const {
    const std::vector<Body> all = bodies();
    for (bool top : {true, false})
        for (const Body &b : all) {
            if (!markRect(b, top).adjusted(-2, -2, 2, 2).contains(point))
                continue;
            QStringList lines;
            lines << tr("%1 at %2")
                         .arg(QString::fromStdString(b.name), readableValueText(b.position));
            if (b.effector && b.reach > 0)
                lines << tr("reach %1 m").arg(readableNumberText(b.reach));
            if (b.safety > 0)
                lines << tr("safety %1 m").arg(readableNumberText(b.safety));
            if (!b.holding.empty())
                lines << tr("holding %1").arg(QString::fromStdString(b.holding));
            lines << tr("exactly: %1").arg(exactValueText(b.position));
            return lines.join(QLatin1Char('\n'));
        }
    return toolTip();
}

bool WorldCanvas::event(QEvent *event) {
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        QToolTip::showText(help->globalPos(), toolTipAt(help->pos()), this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace yalta::monitor
