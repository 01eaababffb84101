#include "simulation/chart_scene.h"

#include "simulation/chart_bar_item.h"
#include "simulation/chart_failure_item.h"

#include <QFont>
#include <QFontMetricsF>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsSimpleTextItem>
#include <QPen>
#include <algorithm>
#include <cmath>

namespace yalta::simulation {

namespace {

constexpr double kMargin = 8.0;
constexpr double kRightMargin = 16.0;
constexpr double kIndent = 14.0; // per composite level
constexpr double kBarHeight = 14.0;
constexpr double kMinTickGap = 70.0; // pixels between two labelled ticks, at least
constexpr double kMinPixelsPerSecond = 0.01;
constexpr double kMaxPixelsPerSecond = 20'000.0;

// A tick step of 1, 2 or 5 times a power of ten, at least minStep.
double tickStep(double minStep) {
    double power = std::pow(10.0, std::floor(std::log10(minStep)));
    for (double factor : {1.0, 2.0, 5.0, 10.0})
        if (factor * power >= minStep)
            return factor * power;
    return 10.0 * power;
}

// The chart's colours, light on paper and dark on a dark screen.
struct ChartColours {
    QColor background, ink, band, rowLine, axis, grid;
};

ChartColours coloursFor(bool dark) {
    if (dark)
        return {QColor(0x1e, 0x1f, 0x22), QColor(0xdf, 0xe1, 0xe5), QColor(0x2c, 0x31, 0x3a),
                QColor(0x36, 0x39, 0x3e), QColor(0xa0, 0xa4, 0xaa), QColor(0x48, 0x4c, 0x52)};
    return {Qt::white,
            QColor(0x1e, 0x1e, 0x1e),
            QColor(0xee, 0xf1, 0xf6),
            QColor(0xe4, 0xe4, 0xe4),
            QColor(0x55, 0x55, 0x55),
            QColor(0xd0, 0xd0, 0xd0)};
}

QFont groupFont() {
    QFont font;
    font.setBold(true);
    return font;
}

} // namespace

ChartScene::ChartScene(QObject *parent)
    : PaperScene(parent) {
    applyColours();
}

// Every item takes its colour when it is made: the chart is laid out again.
void ChartScene::applyColours() {
    setBackgroundBrush(coloursFor(dark()).background);
    layOut();
}

void ChartScene::setLabelOffset(double offset) {
    m_labelOffset = std::max(0.0, offset);
    if (m_labelColumn)
        m_labelColumn->setX(onPaper() ? 0.0 : m_labelOffset);
}

void ChartScene::showResult(const lang::Program &program, sim::SimulationResult result) {
    m_rows = sim::chartRows(program, result);
    m_result = std::move(result);
    m_hasResult = true;
    layOut();
}

void ChartScene::clearResult() {
    m_rows.clear();
    m_result = {};
    m_hasResult = false;
    layOut();
}

void ChartScene::setPixelsPerSecond(double pixelsPerSecond) {
    m_pixelsPerSecond = std::clamp(pixelsPerSecond, kMinPixelsPerSecond, kMaxPixelsPerSecond);
    layOut();
}

double ChartScene::endTime() const {
    double end = m_result.endTime;
    for (const sim::ChartRow &row : m_rows)
        for (const auto &bar : row.bars)
            end = std::max(end, bar.second);
    return end;
}

double ChartScene::fittingPixelsPerSecond(double width) const {
    double room = width - m_timeOrigin - kRightMargin - kMargin;
    double end = endTime();
    if (end <= 0 || room <= 0)
        return m_pixelsPerSecond;
    return std::clamp(room / end, kMinPixelsPerSecond, kMaxPixelsPerSecond);
}

void ChartScene::layOut() {
    clear();
    m_labelColumn = nullptr;
    m_bars.clear();
    m_failureMarks.clear();
    const ChartColours colours = coloursFor(dark());
    if (!m_hasResult) {
        QGraphicsSimpleTextItem *text =
            addSimpleText(tr("No simulation yet: choose the durations, then Run or Explore."));
        text->setBrush(colours.ink);
        text->setPos(kMargin, kMargin);
        setSceneRect(itemsBoundingRect().adjusted(-kMargin, -kMargin, kMargin, kMargin));
        return;
    }
    QFontMetricsF plain{QFont()};
    QFontMetricsF bold{groupFont()};
    double labelWidth = 0;
    for (const sim::ChartRow &row : m_rows) {
        const QString text = QString::fromStdString(row.label);
        labelWidth =
            std::max(labelWidth, row.kind == sim::ChartRow::Kind::Group
                                     ? bold.horizontalAdvance(text)
                                     : row.depth * kIndent + plain.horizontalAdvance(text));
    }
    m_timeOrigin = kMargin + labelWidth + 2 * kMargin;
    const double end = endTime();
    const double right = xOf(end) + kRightMargin; // room for a cross at the very end

    const double bottom = kAxisHeight + m_rows.size() * kRowHeight;
    // The label column: over the bars that scroll under it, below nothing.
    m_labelColumn =
        addRect(0, 0, m_timeOrigin - kMargin, bottom + kMargin, Qt::NoPen, colours.background);
    m_labelColumn->setZValue(10);
    auto inColumn = [this](QGraphicsItem *item) {
        item->setParentItem(m_labelColumn);
        return item;
    };
    double y = kAxisHeight;
    for (const sim::ChartRow &row : m_rows) {
        const QString label = QString::fromStdString(row.label);
        const double barY = y + (kRowHeight - kBarHeight) / 2;
        if (row.kind == sim::ChartRow::Kind::Group) {
            QGraphicsRectItem *band = addRect(0, y, right, kRowHeight, Qt::NoPen, colours.band);
            band->setZValue(-2);
            inColumn(addRect(0, y, m_timeOrigin - kMargin, kRowHeight, Qt::NoPen, colours.band));
            QGraphicsSimpleTextItem *text = addSimpleText(label, groupFont());
            text->setBrush(colours.ink);
            text->setPos(kMargin, y + (kRowHeight - bold.height()) / 2);
            inColumn(text);
        } else {
            QGraphicsSimpleTextItem *text = addSimpleText(label);
            text->setBrush(colours.ink);
            text->setPos(kMargin + row.depth * kIndent, y + (kRowHeight - plain.height()) / 2);
            text->setToolTip(label);
            inColumn(text);
            addLine(m_timeOrigin, y + kRowHeight, right, y + kRowHeight, QPen(colours.rowLine))
                ->setZValue(-1);
        }
        if (row.kind == sim::ChartRow::Kind::Action) {
            for (const sim::ActionInterval &a : m_result.actions) {
                if (a.name != row.label)
                    continue;
                auto *bar =
                    new ChartBarItem(ChartBarItem::Kind::Action, label, a.start, a.end, a.ended);
                bar->place(m_timeOrigin, m_pixelsPerSecond, barY, kBarHeight);
                addItem(bar);
                m_bars.push_back(bar);
            }
            for (const sim::PreFailure &f : m_result.failures) {
                if (f.action != row.label)
                    continue;
                auto *mark = new ChartFailureItem(f);
                mark->place(m_timeOrigin, m_pixelsPerSecond, barY, kBarHeight);
                addItem(mark);
                m_failureMarks.push_back(mark);
            }
        } else if (row.kind == sim::ChartRow::Kind::Fact) {
            for (const auto &[from, to] : row.bars) {
                auto *bar = new ChartBarItem(ChartBarItem::Kind::Fact, label, from, to, true);
                bar->place(m_timeOrigin, m_pixelsPerSecond, barY, kBarHeight);
                addItem(bar);
                m_bars.push_back(bar);
            }
        }
        y += kRowHeight;
    }
    drawAxis(kAxisHeight, y, end);
    setSceneRect(QRectF(0, 0, right + kMargin, y + kMargin));
    setLabelOffset(m_labelOffset);
}

void ChartScene::drawAxis(double top, double bottom, double end) {
    const ChartColours colours = coloursFor(dark());
    const QPen axisPen(colours.axis);
    const QPen gridPen(colours.grid, 0, Qt::DotLine);
    addLine(m_timeOrigin, top, xOf(end), top, axisPen);
    const double step = tickStep(kMinTickGap / m_pixelsPerSecond);
    const double minor = step / 5;
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    const long long minorCount = static_cast<long long>(std::floor(end / minor + 1e-9));
    for (long long i = 0; i <= minorCount; ++i) {
        const double t = i * minor;
        const double x = xOf(t);
        const bool labelled = i % 5 == 0;
        addLine(x, top - (labelled ? 7 : 3), x, top, axisPen);
        if (!labelled)
            continue;
        addLine(x, top, x, bottom, gridPen)->setZValue(-1.5);
        // As many decimals as the step has, so that 0.1 * 7 reads 0.7.
        QGraphicsSimpleTextItem *text = addSimpleText(QString::number(t, 'f', decimals));
        text->setBrush(colours.ink);
        text->setPos(x - text->boundingRect().width() / 2, top - 9 - text->boundingRect().height());
    }
    QGraphicsSimpleTextItem *unit = addSimpleText(tr("time (s)"));
    unit->setBrush(colours.ink);
    unit->setPos(kMargin, top - 9 - unit->boundingRect().height());
    unit->setParentItem(m_labelColumn);
}

void ChartScene::mousePressEvent(QGraphicsSceneMouseEvent *event) {
    if (event->button() == Qt::LeftButton) {
        const QList<QGraphicsItem *> under = items(event->scenePos());
        for (QGraphicsItem *item : under) {
            auto *bar = dynamic_cast<ChartBarItem *>(item);
            if (bar && bar->kind() == ChartBarItem::Kind::Action) {
                emit actionActivated(bar->label());
                event->accept();
                return;
            }
        }
    }
    QGraphicsScene::mousePressEvent(event);
}

} // namespace yalta::simulation
