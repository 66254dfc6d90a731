// A template's label in seven-segment strokes, drawn here as rectangles (no
// font): each digit is the segments a seven-segment display lights for it,
// each segment a rectangle apart from its neighbours, so that each is
// engraved as a pocket of its own; a dash is the middle segment.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace platefit {

// A digit's box and strokes, mm: tall enough to read on a printed wall, the
// strokes as wide as a printer's 0.4 mm nozzle.
inline constexpr float kDigitHeightMm = 2.4f;
inline constexpr float kDigitWidthMm = 1.5f;
inline constexpr float kSegmentStrokeMm = 0.4f;
inline constexpr float kSegmentGapMm = 0.1f;   // between a segment and the next
inline constexpr float kDigitSpacingMm = 0.6f; // between one character's box and the next

struct SegmentRect {
    glm::vec2 min{0.0f}; // x to the right of the text's start, y up from its foot
    glm::vec2 max{0.0f};
};

// The plate numbers as a label: "1", "1-2", "3-4-12".
std::string plateNumbersText(const std::vector<std::size_t>& numbers);

// The width of the text's boxes and spacings, mm.
float sevenSegmentWidth(std::string_view text);

// The segments of the text, characters left to right; a character other
// than a digit or '-' is a programming error (empty text for it).
std::vector<SegmentRect> sevenSegmentText(std::string_view text);

} // namespace platefit
