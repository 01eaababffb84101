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

    // Dark colours for a dark theme on screen; light paper otherwise (paper_scene.h).
    bool dark() const { return m_dark; }
    void setDark(bool dark) { m_dark = dark; }

    // The scene's background.
    QColor paper() const { return m_dark ? QColor(0x1e, 0x1f, 0x22) : QColor(0xfc, 0xfc, 0xfd); }
    QColor ink() const { return m_dark ? QColor(0xdf, 0xe1, 0xe5) : QColor(0x30, 0x36, 0x3d); }
    QColor mutedInk() const { return m_dark ? QColor(0x9a, 0xa2, 0xad) : QColor(0x6a, 0x73, 0x7d); }
    QColor connector() const {
        return m_dark ? QColor(0x8b, 0x94, 0x9e) : QColor(0x57, 0x60, 0x6a);
    }
    QColor guardInk() const { return m_dark ? QColor(0xe8, 0xa8, 0x4c) : QColor(0x8a, 0x4b, 0x08); }
    QColor choiceInk() const {
        return m_dark ? QColor(0xb8, 0x96, 0xff) : QColor(0x6f, 0x42, 0xc1);
    }
    QColor loopInk() const { return m_dark ? QColor(0x4f, 0xb3, 0xe0) : QColor(0x0b, 0x6e, 0x99); }
    QColor syncInk(bool with) const {
        if (m_dark)
            return with ? QColor(0xd6, 0x7a, 0xd6) : QColor(0x6c, 0x9c, 0xff);
        return with ? QColor(0x9a, 0x3b, 0x9a) : QColor(0x1f, 0x4f, 0xb0);
    }
    QColor selection() const {
        return m_dark ? QColor(0x5b, 0x9b, 0xff) : QColor(0x1a, 0x73, 0xe8);
    }
    // The backgrounds of a guard's caption, a branch number's disc, an event box, a
    // decision diamond and an operator's choice disc.
    QColor guardFill() const {
        return m_dark ? QColor(0x3a, 0x33, 0x22) : QColor(0xff, 0xfb, 0xf0);
    }
    QColor discFill() const { return m_dark ? QColor(0x2b, 0x2d, 0x30) : QColor(0xff, 0xff, 0xff); }
    QColor eventFill() const {
        return m_dark ? QColor(0x3a, 0x35, 0x26) : QColor(0xfd, 0xf6, 0xe3);
    }
    QColor decisionFill() const {
        return m_dark ? QColor(0x4a, 0x3b, 0x20) : QColor(0xff, 0xf1, 0xd6);
    }
    QColor choiceFill() const {
        return m_dark ? QColor(0x3b, 0x30, 0x55) : QColor(0xf0, 0xe8, 0xff);
    }

private:
    QFont m_title;
    QFont m_subtitle;
    QFont m_caption;
    QFontMetricsF m_titleMetrics;
    QFontMetricsF m_subtitleMetrics;
    QFontMetricsF m_captionMetrics;
    mutable QHash<QString, QPixmap> m_icons;
    bool m_dark = false;
    // The advance of each printable ASCII character, per role: names are ASCII, and
    // summing advances is many times faster than shaping each text (a 5,000-action plan
    // measures some 15,000 texts).
    std::array<std::array<double, 128>, 3> m_asciiAdvance{};
};

} // namespace yalta::editor::diagram
