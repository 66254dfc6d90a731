// A label's seven-segment strokes (see seven_segment.h).
#include "planning/template/seven_segment.h"

#include <array>
#include <cstdint>

namespace platefit {

namespace {

// The segments by their usual letters: a top, b upper right, c lower right,
// d bottom, e lower left, f upper left, g middle.
enum Segment : std::uint8_t { A = 1, B = 2, C = 4, D = 8, E = 16, F = 32, G = 64 };

// What a display lights for each digit.
constexpr std::array<std::uint8_t, 10> kDigitSegments{
    A | B | C | D | E | F, B | C,         A | B | G | E | D,
    A | B | G | C | D,     F | G | B | C, A | F | G | C | D,
    A | F | G | E | D | C, A | B | C,     A | B | C | D | E | F | G,
    A | B | C | D | F | G};

// Segment `segment` of a character whose box starts at x.
SegmentRect segmentRect(Segment segment, float x)
{
    constexpr float w = kDigitWidthMm, h = kDigitHeightMm, t = kSegmentStrokeMm, g = kSegmentGapMm;
    constexpr float middle = 0.5f * h;
    const glm::vec2 at(x, 0.0f);
    auto rect = [&](float x0, float y0, float x1, float y1) {
        return SegmentRect{at + glm::vec2(x0, y0), at + glm::vec2(x1, y1)};
    };
    switch (segment) {
    case A: return rect(t + g, h - t, w - t - g, h);
    case B: return rect(w - t, middle + 0.5f * g, w, h - g);
    case C: return rect(w - t, g, w, middle - 0.5f * g);
    case D: return rect(t + g, 0.0f, w - t - g, t);
    case E: return rect(0.0f, g, t, middle - 0.5f * g);
    case F: return rect(0.0f, middle + 0.5f * g, t, h - g);
    case G: return rect(t + g, middle - 0.5f * t, w - t - g, middle + 0.5f * t);
    }
    return {};
}

} // namespace

std::string plateNumbersText(const std::vector<std::size_t>& numbers)
{
    std::string text;
    for (std::size_t i = 0; i < numbers.size(); ++i) {
        text += (i == 0 ? "" : "-") + std::to_string(numbers[i]);
    }
    return text;
}

float sevenSegmentWidth(std::string_view text)
{
    return text.empty() ? 0.0f
                        : float(text.size()) * kDigitWidthMm + float(text.size() - 1) * kDigitSpacingMm;
}

std::vector<SegmentRect> sevenSegmentText(std::string_view text)
{
    std::vector<SegmentRect> rects;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c < '0' || c > '9') && c != '-') {
            return {};
        }
        const std::uint8_t lit = c == '-' ? std::uint8_t(G) : kDigitSegments[std::size_t(c - '0')];
        const float x = float(i) * (kDigitWidthMm + kDigitSpacingMm);
        for (const Segment segment : {A, B, C, D, E, F, G}) {
            if ((lit & segment) != 0) {
                rects.push_back(segmentRect(segment, x));
            }
        }
    }
    return rects;
}

} // namespace platefit
