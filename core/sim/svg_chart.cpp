#include "sim/svg_chart.h"

#include "expr/value.h"
#include "sim/chart_rows.h"

#include <algorithm>
#include <cmath>

namespace yalta::sim {

namespace {

constexpr double kLabelWidth = 300;
constexpr double kPlotWidth = 720;
constexpr double kRowHeight = 20;
constexpr double kTop = 40; // the axis and its tick labels
constexpr double kMargin = 10;

std::string escaped(const std::string &text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string num(double d) {
    return expr::numberText(std::round(d * 100) / 100);
}

// A tick step of 1, 2 or 5 times a power of ten that gives about ten ticks.
double tickStep(double span) {
    double raw = span / 10;
    double power = std::pow(10, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= raw)
            return m * power;
    return 10 * power;
}

const char *kindClass(ChartRow::Kind kind) {
    switch (kind) {
    case ChartRow::Kind::Group:
        return "group";
    case ChartRow::Kind::Action:
        return "action";
    case ChartRow::Kind::Fact:
        return "fact";
    }
    return "?";
}

} // namespace

std::string svgChart(const lang::Program &program, const SimulationResult &result) {
    std::vector<ChartRow> rows = chartRows(program, result);
    double span = result.endTime > 0 ? result.endTime : 1.0;
    auto x = [&](double t) {
        return kLabelWidth + kPlotWidth * std::clamp(t / span, 0.0, 1.0);
    };
    double height = kTop + kRowHeight * static_cast<double>(rows.size()) + kMargin;
    double width = kLabelWidth + kPlotWidth + 3 * kMargin;

    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\""
           + num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height)
           + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
    out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

    // The time axis: a line along the top, a tick, its label and a faint grid line each step.
    double step = tickStep(span);
    double bottom = height - kMargin;
    out += "<g class=\"axis\" stroke=\"#444\">\n<line x1=\"" + num(x(0)) + "\" y1=\""
           + num(kTop - 8) + "\" x2=\"" + num(x(span)) + "\" y2=\"" + num(kTop - 8) + "\"/>\n";
    for (double t = 0; t <= span + step / 1000; t += step) {
        out += "<line x1=\"" + num(x(t)) + "\" y1=\"" + num(kTop - 12) + "\" x2=\"" + num(x(t))
               + "\" y2=\"" + num(kTop - 8) + "\"/>";
        out += "<line x1=\"" + num(x(t)) + "\" y1=\"" + num(kTop - 8) + "\" x2=\"" + num(x(t))
               + "\" y2=\"" + num(bottom) + "\" stroke=\"#ddd\"/>";
        out += "<text x=\"" + num(x(t)) + "\" y=\"" + num(kTop - 16)
               + "\" text-anchor=\"middle\" stroke=\"none\">" + num(t) + "</text>\n";
    }
    out += "<text x=\"" + num(kMargin) + "\" y=\"" + num(kTop - 16)
           + "\" stroke=\"none\">time (s)</text>\n</g>\n";

    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ChartRow &row = rows[i];
        double y = kTop + kRowHeight * static_cast<double>(i);
        out += "<g class=\"row " + std::string(kindClass(row.kind)) + "\">";
        double indent = kMargin + (row.kind == ChartRow::Kind::Group ? 0 : 12 + 12 * row.depth);
        out += "<text x=\"" + num(indent) + "\" y=\"" + num(y + 14) + "\""
               + (row.kind == ChartRow::Kind::Group ? " font-weight=\"bold\"" : "") + ">"
               + escaped(row.label) + "</text>";
        // Facts green, actions blue; an action that never ended orange with a dashed edge.
        std::string style = row.kind == ChartRow::Kind::Fact ? "fill=\"#5aa469\""
                            : row.unfinished
                                ? "fill=\"#e8a33c\" stroke=\"#8a5a12\" stroke-dasharray=\"4 2\""
                                : "fill=\"#4a78c2\"";
        for (const auto &[from, to] : row.bars) {
            double w = std::max(1.0, x(to) - x(from)); // an instant still shows
            out += "<rect x=\"" + num(x(from)) + "\" y=\"" + num(y + 3) + "\" width=\"" + num(w)
                   + "\" height=\"" + num(kRowHeight - 6) + "\" " + style + "><title>"
                   + escaped(row.label) + ": " + num(from) + " - " + num(to) + " s</title></rect>";
        }
        for (double t : row.failures)
            out += "<path class=\"failure\" d=\"M" + num(x(t) - 5) + "," + num(y + 5) + " L"
                   + num(x(t) + 5) + "," + num(y + 15) + " M" + num(x(t) - 5) + "," + num(y + 15)
                   + " L" + num(x(t) + 5) + "," + num(y + 5)
                   + "\" stroke=\"#d62728\" stroke-width=\"2\"><title>preconditions failed at "
                   + num(t) + " s</title></path>";
        out += "</g>\n";
    }
    out += "</svg>\n";
    return out;
}

} // namespace yalta::sim
