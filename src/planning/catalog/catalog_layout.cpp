// Reading and checking a shaped plate's layout (detail/catalog_layout.h). The
// checks run on the layout as read, so a message says which hole, node or bar
// is wrong and by how much.
#include "planning/catalog/detail/catalog_layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <nlohmann/json.hpp>

#include "core/number_text.h"
#include "planning/catalog/catalog_rings.h"

namespace platefit {

namespace {

using nlohmann::json;

std::string vertexName(const PlateLayout& layout, int v)
{
    return layout.isNode(v) ? "node " + std::to_string(v - int(layout.holes.size()))
                            : "hole " + std::to_string(v);
}

std::string barName(std::size_t b) { return "bars[" + std::to_string(b) + "]"; }

std::string barWithEnds(const PlateLayout& layout, std::size_t b)
{
    return barName(b) + " (" + vertexName(layout, layout.bars[b][0]) + " to " +
           vertexName(layout, layout.bars[b][1]) + ")";
}

float pointSegmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b)
{
    const glm::vec2 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::distance(p, a + t * ab);
}

float cross(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

float segmentDistance(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d)
{
    const float abc = cross(b - a, c - a), abd = cross(b - a, d - a);
    const float cda = cross(d - c, a - c), cdb = cross(d - c, b - c);
    if (((abc > 0.0f) != (abd > 0.0f)) && ((cda > 0.0f) != (cdb > 0.0f))) {
        return 0.0f; // they cross
    }
    return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d),
                     pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)});
}

int findRoot(std::vector<int>& parent, int v)
{
    while (parent[std::size_t(v)] != v) {
        v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
    }
    return v;
}

// Counts, coordinates and indices: what must hold before any geometry is measured.
Status checkStructure(const PlateLayout& layout)
{
    if (layout.holes.size() < std::size_t(kMinLayoutHoles) ||
        layout.holes.size() > std::size_t(kMaxLayoutHoles)) {
        return fail("the layout has " + std::to_string(layout.holes.size()) + " holes; a shaped plate has " +
                    std::to_string(kMinLayoutHoles) + " to " + std::to_string(kMaxLayoutHoles));
    }
    if (layout.nodes.size() > std::size_t(kMaxLayoutNodes)) {
        return fail("the layout has " + std::to_string(layout.nodes.size()) + " nodes; a plate has at most " +
                    std::to_string(kMaxLayoutNodes));
    }
    for (int v = 0; v < layout.vertices(); ++v) {
        const glm::vec2 p = layout.vertex(v);
        const std::string where = (layout.isNode(v) ? "nodes[" + std::to_string(v - int(layout.holes.size()))
                                                    : "holes[" + std::to_string(v)) +
                                  "]";
        for (int k = 0; k < 2; ++k) {
            if (Status ok =
                    limits::checkRange(where + "[" + std::to_string(k) + "]", p[k], kLayoutCoordinateMm);
                !ok) {
                return ok;
            }
        }
    }
    for (std::size_t b = 0; b < layout.bars.size(); ++b) {
        for (const int v : layout.bars[b]) {
            if (v < 0 || v >= layout.vertices()) {
                return fail(barName(b) + " joins vertex " + std::to_string(v) + ", but the layout has " +
                            std::to_string(layout.vertices()) + " (holes from 0, then nodes)");
            }
        }
        if (layout.bars[b][0] == layout.bars[b][1]) {
            return fail(barName(b) + " joins " + vertexName(layout, layout.bars[b][0]) + " to itself");
        }
        for (std::size_t e = 0; e < b; ++e) {
            const auto& [p, q] = layout.bars[e];
            if ((p == layout.bars[b][0] && q == layout.bars[b][1]) ||
                (q == layout.bars[b][0] && p == layout.bars[b][1])) {
                return fail(barWithEnds(layout, b) + " is a second bar between them (" + barName(e) + ")");
            }
        }
    }
    return Done{};
}

// The bars form a tree: no loop, every vertex reached.
Status checkTree(const PlateLayout& layout)
{
    std::vector<int> parent(std::size_t(layout.vertices()));
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t b = 0; b < layout.bars.size(); ++b) {
        const int a = findRoot(parent, layout.bars[b][0]), c = findRoot(parent, layout.bars[b][1]);
        if (a == c) {
            return fail(
                "the layout has a loop: " + barWithEnds(layout, b) +
                " joins two vertices the bars before it already connect (a plate's bars form a tree)");
        }
        parent[std::size_t(a)] = c;
    }
    for (int v = 1; v < layout.vertices(); ++v) {
        if (findRoot(parent, v) != findRoot(parent, 0)) {
            return fail("the layout is not connected: no bars lead from hole 0 to " + vertexName(layout, v));
        }
    }
    for (int v = int(layout.holes.size()); v < layout.vertices(); ++v) {
        const auto bars =
            std::count_if(layout.bars.begin(), layout.bars.end(),
                          [v](const std::array<int, 2>& bar) { return bar[0] == v || bar[1] == v; });
        if (bars < 2) {
            return fail(vertexName(layout, v) + " joins only " + std::to_string(bars) +
                        " bar; a node (a junction without a hole) joins at least 2");
        }
    }
    return Done{};
}

// Lengths, the angles between ports, and room between what is not joined.
Status checkGeometry(const PlateLayout& layout, float ringOuterDiameter, float barWidth)
{
    const float shortest = ringOuterDiameter + kLayoutClearanceMm;
    for (std::size_t b = 0; b < layout.bars.size(); ++b) {
        const float length =
            glm::distance(layout.vertex(layout.bars[b][0]), layout.vertex(layout.bars[b][1]));
        if (length < shortest) {
            return fail(barWithEnds(layout, b) + " is " + numberText(length, 4) +
                        " mm long; a bar needs at least " + numberText(shortest, 4) +
                        " mm (the ring outer diameter " + numberText(ringOuterDiameter) + " mm and " +
                        numberText(kLayoutClearanceMm) + " mm of bar between the rims)");
        }
    }
    const RingDimensions dims{1.0f, ringOuterDiameter, 0.0f, 0.0f, barWidth};
    const float least = minPortAngle(dims);
    for (int v = 0; v < layout.vertices(); ++v) {
        const std::vector<glm::vec3> axes = vertexPortAxes(layout, v);
        std::vector<std::size_t> bars;
        for (std::size_t b = 0; b < layout.bars.size(); ++b) {
            if (layout.bars[b][0] == v || layout.bars[b][1] == v) {
                bars.push_back(b);
            }
        }
        for (std::size_t i = 0; i < axes.size(); ++i) {
            for (std::size_t j = 0; j < i; ++j) {
                const float angle = portAngleBetween(axes[i], axes[j]);
                if (angle < least) {
                    return fail("at " + vertexName(layout, v) + ", " + barName(bars[j]) + " and " +
                                barName(bars[i]) + " are " + numberText(glm::degrees(angle), 3) +
                                " degrees apart; their tabs need at least " +
                                numberText(glm::degrees(least), 3) +
                                " degrees (2 asin(bar width / ring outer diameter) and a margin)");
                }
            }
        }
    }
    const auto joined = [&](int a, int c) {
        return std::any_of(layout.bars.begin(), layout.bars.end(), [&](const std::array<int, 2>& bar) {
            return (bar[0] == a && bar[1] == c) || (bar[0] == c && bar[1] == a);
        });
    };
    for (int a = 0; a < layout.vertices(); ++a) {
        for (int c = 0; c < a; ++c) {
            const float apart = glm::distance(layout.vertex(a), layout.vertex(c));
            if (!joined(a, c) && apart < shortest) {
                return fail(vertexName(layout, c) + " and " + vertexName(layout, a) + " are " +
                            numberText(apart, 4) + " mm apart; rings not joined by a bar need at least " +
                            numberText(shortest, 4) + " mm between centres");
            }
        }
    }
    const float ringReach = 0.5f * ringOuterDiameter + 0.5f * barWidth + kLayoutClearanceMm;
    const float barReach = barWidth + kLayoutClearanceMm;
    for (std::size_t b = 0; b < layout.bars.size(); ++b) {
        const glm::vec2 p = layout.vertex(layout.bars[b][0]), q = layout.vertex(layout.bars[b][1]);
        for (int v = 0; v < layout.vertices(); ++v) {
            const float apart = pointSegmentDistance(layout.vertex(v), p, q);
            if (v != layout.bars[b][0] && v != layout.bars[b][1] && apart < ringReach) {
                return fail(barWithEnds(layout, b) + " passes " + numberText(apart, 4) + " mm from " +
                            vertexName(layout, v) + "; a bar keeps " + numberText(ringReach, 4) +
                            " mm from the centre of a ring it does not join");
            }
        }
        for (std::size_t e = 0; e < b; ++e) {
            const auto& [r, s] = layout.bars[e];
            if (r == layout.bars[b][0] || r == layout.bars[b][1] || s == layout.bars[b][0] ||
                s == layout.bars[b][1]) {
                continue; // bars that meet are kept apart by their angle
            }
            const float apart = segmentDistance(p, q, layout.vertex(r), layout.vertex(s));
            if (apart < barReach) {
                return fail(barName(e) + " and " + barName(b) + " pass " + numberText(apart, 4) +
                            " mm apart; bars that do not meet keep " + numberText(barReach, 4) +
                            " mm between their middle lines");
            }
        }
    }
    return Done{};
}

// "[x, y]" within range, or the problem.
Expected<glm::vec2> readPoint(const json& value, const std::string& where)
{
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
        return fail(where + " must be [x, y], two numbers in mm");
    }
    glm::vec2 point(0.0f);
    for (std::size_t k = 0; k < 2; ++k) {
        const double c = value[k].get<double>();
        if (Status ok = limits::checkRange(where + "[" + std::to_string(k) + "]", c, kLayoutCoordinateMm);
            !ok) {
            return fail(ok.error());
        }
        point[int(k)] = float(c);
    }
    return point;
}

Expected<std::vector<glm::vec2>> readPoints(const json& plate, const char* key, std::size_t most)
{
    std::vector<glm::vec2> points;
    if (!plate.contains(key)) {
        return points;
    }
    const json& list = plate[key];
    if (!list.is_array()) {
        return fail(std::string("field '") + key + "' must be a list of [x, y]");
    }
    if (list.size() > most) {
        return fail(std::string("field '") + key + "' has " + std::to_string(list.size()) +
                    " points; a plate has at most " + std::to_string(most));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
        Expected<glm::vec2> point = readPoint(list[i], std::string(key) + "[" + std::to_string(i) + "]");
        if (!point) {
            return fail(point.error());
        }
        points.push_back(*point);
    }
    return points;
}

Expected<std::vector<std::array<int, 2>>> readBars(const json& plate)
{
    if (!plate.contains("bars") || !plate["bars"].is_array()) {
        return fail("field 'bars' must be a list of [i, j] (indices into the holes, then the nodes)");
    }
    const json& list = plate["bars"];
    // A tree of at most 40 vertices has 39 bars; more is refused before the bars are looked at.
    if (list.size() >= std::size_t(kMaxLayoutHoles + kMaxLayoutNodes)) {
        return fail("field 'bars' has " + std::to_string(list.size()) + " bars, more than a plate of " +
                    std::to_string(kMaxLayoutHoles + kMaxLayoutNodes) + " vertices has");
    }
    std::vector<std::array<int, 2>> bars;
    for (std::size_t b = 0; b < list.size(); ++b) {
        const json& bar = list[b];
        const auto index = [](const json& v) {
            return v.is_number_integer() && v.get<std::int64_t>() >= -1000000 &&
                   v.get<std::int64_t>() <= 1000000;
        };
        if (!bar.is_array() || bar.size() != 2 || !index(bar[0]) || !index(bar[1])) {
            return fail(barName(b) + " must be [i, j], two vertex indices (holes from 0, then nodes)");
        }
        bars.push_back({int(bar[0].get<std::int64_t>()), int(bar[1].get<std::int64_t>())});
    }
    return bars;
}

} // namespace

Status checkLayout(const PlateLayout& layout, float ringOuterDiameter, float barWidth)
{
    if (Status ok = checkStructure(layout); !ok) {
        return ok;
    }
    if (Status ok = checkTree(layout); !ok) {
        return ok;
    }
    return checkGeometry(layout, ringOuterDiameter, barWidth);
}

Expected<PlateLayout> parseLayout(const json& plate, float ringOuterDiameter, float barWidth,
                                  const std::string& named)
{
    if (!plate.contains("holes") || !plate["holes"].is_array()) {
        return fail(named + ": field 'holes' must be a list of [x, y] (mm)");
    }
    Expected<std::vector<glm::vec2>> holes = readPoints(plate, "holes", std::size_t(kMaxLayoutHoles));
    if (!holes) {
        return fail(named + ": " + holes.error());
    }
    Expected<std::vector<glm::vec2>> nodes = readPoints(plate, "nodes", std::size_t(kMaxLayoutNodes));
    if (!nodes) {
        return fail(named + ": " + nodes.error());
    }
    Expected<std::vector<std::array<int, 2>>> bars = readBars(plate);
    if (!bars) {
        return fail(named + ": " + bars.error());
    }
    PlateLayout layout{std::move(*holes), std::move(*nodes), std::move(*bars)};
    if (Status ok = checkLayout(layout, ringOuterDiameter, barWidth); !ok) {
        return fail(named + ": " + ok.error());
    }
    return layout;
}

} // namespace platefit
