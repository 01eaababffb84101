#include "monitor/world_canvas.h"

#include "kb/knowledge_base.h"
#include "monitor/run_session.h"
#include "world/world.h"

#include <QPaintEvent>
#include <QPainter>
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
    // Labels last, each moved down below the ones it would cover (bodies at one place:
    // the arms and their connectors at the meeting place).
    painter.setPen(pal.color(QPalette::Text));
    const QFontMetricsF metrics(painter.font());
    // Bodies drawn at one point (two arms seen from the side) share one label.
    std::vector<std::pair<QPointF, QStringList>> labels;
    for (const Body *body : order) {
        const QPointF p = at[body->name];
        auto same = std::find_if(labels.begin(), labels.end(),
                                 [&](const auto &l) { return QLineF(l.first, p).length() < 4.0; });
        if (same == labels.end())
            labels.push_back({p, {QString::fromStdString(body->name)}});
        else
            same->second << QString::fromStdString(body->name);
    }
    std::vector<QRectF> placed;
    for (const auto &[p, names] : labels) {
        const QString label = names.join(QStringLiteral(", "));
        QRectF box(p.x() + 8, p.y() - 6 - metrics.ascent(), metrics.horizontalAdvance(label),
                   metrics.height());
        if (box.right() > view.right()) // near the right edge: the label goes to the left
            box.moveRight(p.x() - 8);
        if (box.left() < view.left()) // a long label in a narrow view: kept whole, inside
            box.moveLeft(view.left());
        for (bool moved = true; moved;) {
            moved = false;
            for (const QRectF &other : placed)
                if (other.intersects(box)) {
                    box.moveTop(other.bottom());
                    moved = true;
                }
        }
        placed.push_back(box);
        painter.drawText(box, Qt::AlignLeft | Qt::AlignVCenter, label);
    }
    painter.restore();
}

} // namespace yalta::monitor
