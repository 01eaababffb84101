#include "editor/diagram/text_measure.h"

namespace yalta::editor::diagram {

double FixedPitchMeasure::width(std::string_view text, TextRole role) const {
    int codePoints = 0;
    for (const char c : text)
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) // not a UTF-8 continuation byte
            ++codePoints;
    const double scale = role == TextRole::Caption ? 0.85 : 1.0;
    return codePoints * m_advance * scale;
}

} // namespace yalta::editor::diagram
