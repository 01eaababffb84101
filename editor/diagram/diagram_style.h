#pragma once

#include "editor/diagram/text_measure.h"
#include "exec/node_status.h"

#include <QColor>
#include <QFont>
#include <QFontMetricsF>
#include <QHash>
#include <QPixmap>
#include <QString>
#include <array>
#include <optional>

namespace yalta::editor::diagram {

// Fonts, colours and icons shared by every item of one scene, and the text measure the
// layout uses, so that boxes are sized with the very fonts they are painted with. Icons
// are SVG files (resources/icons/diagram/NAME.svg) rendered once per size and kept:
// rendering SVG in every paint would be far too slow for large plans.
class DiagramStyle : public TextMeasure {
public:
    DiagramStyle();

    const QFont &font(TextRole role) const;
    double width(std::string_view text, TextRole role) const override;

    // The icon at size × size device pixels; a null pixmap when there is no such icon.
    QPixmap icon(const std::string &name, int size) const;

    // The fill of an action-like box with this status (none: not running, as in Edit mode).
    QColor fill(std::optional<exec::NodeStatus> status) const;
    // Its border, and the outline of a container with this status.
    QColor border(std::optional<exec::NodeStatus> status) const;

    QColor ink() const { return QColor(0x30, 0x36, 0x3d); }
    QColor mutedInk() const { return QColor(0x6a, 0x73, 0x7d); }
    QColor connector() const { return QColor(0x57, 0x60, 0x6a); }
    QColor guardInk() const { return QColor(0x8a, 0x4b, 0x08); }
    QColor choiceInk() const { return QColor(0x6f, 0x42, 0xc1); }
    QColor loopInk() const { return QColor(0x0b, 0x6e, 0x99); }
    QColor syncInk(bool with) const {
        return with ? QColor(0x9a, 0x3b, 0x9a) : QColor(0x1f, 0x4f, 0xb0);
    }
    QColor selection() const { return QColor(0x1a, 0x73, 0xe8); }

private:
    QFont m_title;
    QFont m_subtitle;
    QFont m_caption;
    QFontMetricsF m_titleMetrics;
    QFontMetricsF m_subtitleMetrics;
    QFontMetricsF m_captionMetrics;
    mutable QHash<QString, QPixmap> m_icons;
    // The advance of each printable ASCII character, per role: names are ASCII, and
    // summing advances is many times faster than shaping each text (a 5,000-action plan
    // measures some 15,000 texts).
    std::array<std::array<double, 128>, 3> m_asciiAdvance{};
};

} // namespace yalta::editor::diagram
