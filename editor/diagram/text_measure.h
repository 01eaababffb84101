#pragma once

#include <string_view>

namespace yalta::editor::diagram {

enum class TextRole { Title, Subtitle, Caption };

// The width of a text as the diagram will draw it. The layout engine asks it and knows
// nothing of fonts, so that it can be tested with a fixed-pitch stand-in and run
// without a QApplication.
class TextMeasure {
public:
    virtual ~TextMeasure() = default;
    virtual double width(std::string_view text, TextRole role) const = 0;
};

// Every code point the same width: for tests and for callers without fonts.
class FixedPitchMeasure : public TextMeasure {
public:
    explicit FixedPitchMeasure(double advance = 7.0)
        : m_advance(advance) {}
    double width(std::string_view text, TextRole role) const override;

private:
    double m_advance;
};

} // namespace yalta::editor::diagram
