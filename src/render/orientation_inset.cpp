// Builds the inset's flat triangles: thick line segments for the axes and for
// the letters, whose strokes are drawn from a tiny built-in vector alphabet.
#include "render/detail/orientation_inset.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace platefit {
namespace {

// Polylines in a box one unit high and 0.7 wide, y up.
using Stroke = std::vector<glm::vec2>;

std::vector<Stroke> letterStrokes(char letter)
{
    const Stroke bowl{{0, 0}, {0, 1}, {0.5f, 1}, {0.7f, 0.85f}, {0.7f, 0.65f}, {0.5f, 0.5f}, {0, 0.5f}};
    switch (letter) {
    case 'A': return {{{0, 0}, {0.35f, 1}, {0.7f, 0}}, {{0.12f, 0.35f}, {0.58f, 0.35f}}};
    case 'P': return {bowl};
    case 'R': return {bowl, {{0.3f, 0.5f}, {0.7f, 0}}};
    case 'L': return {{{0, 1}, {0, 0}, {0.65f, 0}}};
    case 'S':
        return {{{0.7f, 0.85f},
                 {0.55f, 1},
                 {0.15f, 1},
                 {0, 0.85f},
                 {0, 0.65f},
                 {0.15f, 0.5f},
                 {0.55f, 0.5f},
                 {0.7f, 0.35f},
                 {0.7f, 0.15f},
                 {0.55f, 0},
                 {0.15f, 0},
                 {0, 0.15f}}};
    case 'I': return {{{0.35f, 0}, {0.35f, 1}}, {{0.1f, 1}, {0.6f, 1}}, {{0.1f, 0}, {0.6f, 0}}};
    default: return {};
    }
}

class TriangleSink {
public:
    explicit TriangleSink(float sizePixels) : m_toNdc(2.0f / sizePixels) {}

    // A segment of the given width in pixels, with square caps so polylines join.
    void segment(glm::vec2 a, glm::vec2 b, float width, glm::vec4 color)
    {
        glm::vec2 along = b - a;
        const float length = glm::length(along);
        along = length > 1e-4f ? along / length : glm::vec2(1, 0);
        const glm::vec2 half = 0.5f * width * along;
        const glm::vec2 side{-half.y, half.x};
        const glm::vec2 p0 = a - half - side;
        const glm::vec2 p1 = b + half - side;
        const glm::vec2 p2 = b + half + side;
        const glm::vec2 p3 = a - half + side;
        for (glm::vec2 p : {p0, p1, p2, p0, p2, p3}) {
            vertex(p, color);
        }
    }

    void disc(float radius, glm::vec4 color)
    {
        constexpr int pieces = 40;
        for (int i = 0; i < pieces; ++i) {
            const float a0 = 6.2831853f * static_cast<float>(i) / pieces;
            const float a1 = 6.2831853f * static_cast<float>(i + 1) / pieces;
            vertex({0, 0}, color);
            vertex(radius * glm::vec2(std::cos(a0), std::sin(a0)), color);
            vertex(radius * glm::vec2(std::cos(a1), std::sin(a1)), color);
        }
    }

    std::vector<float> take() { return std::move(m_data); }

private:
    void vertex(glm::vec2 pixel, glm::vec4 color)
    {
        m_data.insert(m_data.end(),
                      {pixel.x * m_toNdc, pixel.y * m_toNdc, color.r, color.g, color.b, color.a});
    }

    float m_toNdc;
    std::vector<float> m_data;
};

struct HalfAxis {
    glm::vec3 world;
    char letter;
    glm::vec3 color;
};

} // namespace

std::vector<float> orientationInsetTriangles(const glm::quat& orientation, float sizePixels)
{
    // Pixels measured from the inset's centre, y up.
    const float radius = 0.5f * sizePixels;
    const float axisLength = 0.56f * radius;
    const float labelDistance = 0.78f * radius;
    const float letterHeight = std::max(0.2f * radius, 7.0f);
    const float axisWidth = std::max(0.05f * radius, 2.0f);
    const float strokeWidth = std::max(0.03f * radius, 1.3f);

    const glm::vec3 red{0.92f, 0.32f, 0.27f};
    const glm::vec3 green{0.38f, 0.82f, 0.38f};
    const glm::vec3 blue{0.38f, 0.58f, 0.98f};
    const std::array<HalfAxis, 6> axes{{{{1, 0, 0}, 'L', red},
                                        {{-1, 0, 0}, 'R', red},
                                        {{0, -1, 0}, 'A', green},
                                        {{0, 1, 0}, 'P', green},
                                        {{0, 0, 1}, 'S', blue},
                                        {{0, 0, -1}, 'I', blue}}};

    struct Placed {
        glm::vec3 eye;
        const HalfAxis* axis;
    };
    std::vector<Placed> placed;
    const glm::quat worldToEye = glm::conjugate(orientation);
    for (const HalfAxis& axis : axes) {
        placed.push_back({worldToEye * axis.world, &axis});
    }
    std::sort(placed.begin(), placed.end(),
              [](const Placed& a, const Placed& b) { return a.eye.z < b.eye.z; });

    const auto isAway = [](const Placed& item) { return item.eye.z < -1e-3f; };
    const auto letterCentre = [&](const Placed& item) {
        return labelDistance * glm::vec2(item.eye.x, item.eye.y);
    };
    // A letter on an axis pointing away is left out where a nearer letter would cover it.
    const auto hiddenLetter = [&](const Placed& item) {
        return isAway(item) && std::any_of(placed.begin(), placed.end(), [&](const Placed& other) {
                   return !isAway(other) &&
                          glm::length(letterCentre(other) - letterCentre(item)) < 1.2f * letterHeight;
               });
    };

    TriangleSink sink(sizePixels);
    sink.disc(radius - 1.0f, {0.0f, 0.0f, 0.0f, 0.45f});
    for (const Placed& item : placed) {
        const bool away = isAway(item);
        const glm::vec2 direction{item.eye.x, item.eye.y};
        const float dim = away ? 0.55f : 1.0f;
        sink.segment({0, 0}, direction * axisLength, axisWidth, glm::vec4(item.axis->color * dim, 1));
        if (hiddenLetter(item)) {
            continue;
        }
        const glm::vec2 origin = letterCentre(item) - letterHeight * glm::vec2(0.35f, 0.5f);
        const glm::vec4 letterColor = away ? glm::vec4(0.7f, 0.7f, 0.7f, 1) : glm::vec4(1, 1, 1, 1);
        for (const Stroke& stroke : letterStrokes(item.axis->letter)) {
            for (std::size_t i = 1; i < stroke.size(); ++i) {
                sink.segment(origin + letterHeight * stroke[i - 1], origin + letterHeight * stroke[i],
                             strokeWidth, letterColor);
            }
        }
    }
    return sink.take();
}

} // namespace platefit
