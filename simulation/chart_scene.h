#pragma once

#include "editor/diagram/paper_scene.h"
#include "sim/chart_rows.h"
#include "sim/simulation_result.h"

#include <QGraphicsRectItem>
#include <vector>

namespace yalta::simulation {

class ChartBarItem;
class ChartFailureItem;

// The simulation chart (report §2.1.2, gui.md §4) as a QGraphicsScene: a time axis with
// ticks, a Gantt row per action under its par branch's heading (sim::chartRows), a red
// cross where its preconditions failed, then a truth row per fact. Zooming in time
// changes the pixels per second and lays the chart out again (the labels keep their
// size). Clicking an action's bar emits actionActivated() with its instance path. The
// row labels are one column item that the view keeps at its left edge when it scrolls in
// time (setLabelOffset); on paper (an export) the column stands at x 0 and the colours
// are light whatever the theme (editor::diagram::PaperScene).
class ChartScene : public editor::diagram::PaperScene {
    Q_OBJECT

public:
    static constexpr double kAxisHeight = 28.0; // the time axis above the rows
    static constexpr double kRowHeight = 22.0;

    explicit ChartScene(QObject *parent = nullptr);

    void showResult(const lang::Program &program, sim::SimulationResult result);
    void clearResult();
    bool hasResult() const { return m_hasResult; }
    const sim::SimulationResult &result() const { return m_result; }
    const std::vector<sim::ChartRow> &rows() const { return m_rows; }

    double pixelsPerSecond() const { return m_pixelsPerSecond; }
    void setPixelsPerSecond(double pixelsPerSecond);
    // The scale at which the whole run fits in width pixels.
    double fittingPixelsPerSecond(double width) const;
    // Scene x of a time and back.
    double xOf(double time) const { return m_timeOrigin + time * m_pixelsPerSecond; }
    double timeAt(double x) const { return (x - m_timeOrigin) / m_pixelsPerSecond; }

    // The frozen label column: its left edge at scene x offset (0 at most: the view's left
    // edge), the row labels and their background in it.
    void setLabelOffset(double offset);
    double labelOffset() const { return m_labelOffset; }
    QGraphicsItem *labelColumn() const { return m_labelColumn; }
    double timeOrigin() const { return m_timeOrigin; }

    const std::vector<ChartBarItem *> &bars() const { return m_bars; }
    const std::vector<ChartFailureItem *> &failureMarks() const { return m_failureMarks; }

signals:
    void actionActivated(const QString &path);

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void applyColours() override;

private:
    void layOut();
    void drawAxis(double top, double bottom, double endTime);
    double endTime() const;

    bool m_hasResult = false;
    sim::SimulationResult m_result;
    std::vector<sim::ChartRow> m_rows;
    double m_pixelsPerSecond = 20.0;
    double m_timeOrigin = 0.0; // scene x of time 0, right of the labels
    double m_labelOffset = 0.0;
    QGraphicsRectItem *m_labelColumn = nullptr;
    std::vector<ChartBarItem *> m_bars;
    std::vector<ChartFailureItem *> m_failureMarks;
};

} // namespace yalta::simulation
