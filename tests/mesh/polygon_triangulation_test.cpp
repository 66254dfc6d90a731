// Ear clipping with holes: the triangles cover the outline less the holes
// exactly once (their areas add up, none is turned over, and every edge is
// either inside, met once each way, or one of the outline's or the holes'),
// in a tilted plane, around a reflex corner that hides the ray's edge, and a
// hole that is not inside is refused.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <utility>

#include "mesh/polygon_triangulation.h"

using namespace platefit;

namespace {

// A tilted plane: flat (x, y) placed in 3D.
const glm::vec3 kOrigin(10.0f, -20.0f, 30.0f);
const glm::vec3 kU = glm::normalize(glm::vec3(1.0f, 0.2f, 0.3f));
const glm::vec3 kNormal = glm::normalize(glm::cross(kU, glm::vec3(0.1f, 1.0f, -0.4f)));
const glm::vec3 kV = glm::cross(kNormal, kU);

struct Polygons {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> outline;
    std::vector<std::vector<std::uint32_t>> holes;

    std::uint32_t add(float x, float y)
    {
        positions.push_back(kOrigin + x * kU + y * kV);
        return std::uint32_t(positions.size() - 1);
    }
    void addOutline(const std::vector<std::pair<float, float>>& corners)
    {
        for (const auto& [x, y] : corners) {
            outline.push_back(add(x, y));
        }
    }
    // A circle's polygon running clockwise, as a hole runs.
    void addCircleHole(float x, float y, float radius, int corners)
    {
        holes.emplace_back();
        for (int i = 0; i < corners; ++i) {
            const float angle = -2.0f * 3.14159265f * float(i) / float(corners);
            holes.back().push_back(add(x + radius * std::cos(angle), y + radius * std::sin(angle)));
        }
    }
    double area(const std::vector<std::uint32_t>& loop) const
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const glm::vec3 a = positions[loop[i]] - kOrigin,
                            b = positions[loop[(i + 1) % loop.size()]] - kOrigin;
            sum += 0.5 * glm::dot(glm::cross(a, b), kNormal);
        }
        return sum;
    }
};

void checkCovered(const Polygons& polygons, const std::vector<glm::uvec3>& triangles)
{
    double expected = polygons.area(polygons.outline);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int>
        edges; // directed, the outline's and holes' reversed
    auto addLoop = [&](const std::vector<std::uint32_t>& loop) {
        for (std::size_t i = 0; i < loop.size(); ++i) {
            ++edges[{loop[(i + 1) % loop.size()], loop[i]}];
        }
    };
    addLoop(polygons.outline);
    for (const auto& hole : polygons.holes) {
        expected += polygons.area(hole); // negative: holes run the other way
        addLoop(hole);
    }
    double sum = 0.0;
    for (const glm::uvec3& t : triangles) {
        const glm::vec3 a = polygons.positions[t.x], b = polygons.positions[t.y], c = polygons.positions[t.z];
        const double area = 0.5 * glm::dot(glm::cross(b - a, c - a), kNormal);
        CHECK(area > 0.0);
        sum += area;
        for (int i = 0; i < 3; ++i) {
            ++edges[{t[i], t[(i + 1) % 3]}];
        }
    }
    CHECK(sum == doctest::Approx(expected).epsilon(1e-4));
    for (const auto& [edge, count] : edges) {
        CAPTURE(edge.first);
        CAPTURE(edge.second);
        CHECK(count == 1);
        CHECK(edges.count({edge.second, edge.first}) == 1);
    }
}

// The polygons split by ear clipping only, and covered exactly once.
std::vector<glm::uvec3> splitAndCheck(const Polygons& polygons)
{
    std::vector<glm::uvec3> triangles;
    const auto split =
        triangulatePolygonWithHoles(polygons.positions, polygons.outline, polygons.holes, triangles);
    REQUIRE(split.earsOnly);
    CHECK_FALSE(split.holeOutside);
    checkCovered(polygons, triangles);
    return triangles;
}

} // namespace

TEST_CASE("a square with two round holes is split around them")
{
    Polygons polygons;
    polygons.addOutline({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    polygons.addCircleHole(3, 5, 1.5f, 24);
    polygons.addCircleHole(7, 4, 0.75f, 19);
    splitAndCheck(polygons);
}

TEST_CASE("a hole behind a reflex corner is joined to a corner it sees")
{
    // A U opening upward: the ray from the hole in the left arm meets the
    // right arm's outer side only past the gap; the inner corners lie in the way.
    Polygons polygons;
    polygons.addOutline({{0, 0}, {12, 0}, {12, 10}, {8, 10}, {8, 3}, {4, 3}, {4, 10}, {0, 10}});
    polygons.addCircleHole(2, 5, 1.0f, 16);
    polygons.addCircleHole(10, 6, 1.0f, 16);
    polygons.addCircleHole(6, 1.5f, 0.6f, 12);
    splitAndCheck(polygons);
}

TEST_CASE("a hole outside the outline or across it is refused and nothing is added")
{
    for (const float x : {15.0f, 9.5f}) {
        CAPTURE(x);
        Polygons polygons;
        polygons.addOutline({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
        polygons.addCircleHole(x, 5, 1.0f, 12);
        std::vector<glm::uvec3> triangles;
        const auto split =
            triangulatePolygonWithHoles(polygons.positions, polygons.outline, polygons.holes, triangles);
        CHECK_FALSE(split.earsOnly);
        CHECK(split.holeOutside == std::optional<std::size_t>(0));
        CHECK(triangles.empty());
    }
}

TEST_CASE("corners in straight runs are cut with a neighbour, never as a triangle of no area")
{
    // A wall's stretch: corners along its foot and top in straight lines, and
    // a row of strokes whose sides line up, as a label's do.
    Polygons polygons;
    polygons.addOutline({{0, 0}, {2, 0}, {4, 0}, {6, 0}, {8, 0}, {8, 4}, {6, 4}, {4, 4}, {2, 4}, {0, 4}});
    for (const float x : {1.0f, 3.0f, 5.0f}) {
        for (const float y : {0.5f, 2.0f}) {
            polygons.holes.push_back({polygons.add(x, y), polygons.add(x, y + 1.4f),
                                      polygons.add(x + 0.4f, y + 1.4f), polygons.add(x + 0.4f, y)});
        }
    }
    for (const glm::uvec3& t : splitAndCheck(polygons)) {
        const glm::vec3 a = polygons.positions[t.x], b = polygons.positions[t.y], c = polygons.positions[t.z];
        CHECK(glm::length(glm::cross(b - a, c - a)) > 1e-3f);
    }
}
