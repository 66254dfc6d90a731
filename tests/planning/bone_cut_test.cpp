// A bone split along a line drawn across it: on a bar whose cut is known (the
// plane the line sweeps through it), and on the skull's zygomatic arch.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "planning/bone/bone.h"
#include "planning/fragments/bone_cut.h"
#include "planning/fragments/fragments.h"
#include "support/fragment_shapes.h"
#include "support/synthetic_surfaces.h"

namespace platefit {

namespace {

std::shared_ptr<const Surface> barSurface()
{
    auto surface = Surface::build(std::make_shared<const TriMesh>(test::splittableBar()));
    REQUIRE(surface);
    return *surface;
}

// A line across the bar's top at x = x0, from y = fromY to toY.
CutLine lineAcrossTop(float x0, float fromY, float toY)
{
    CutLine line;
    for (int i = 0; i <= 8; ++i) {
        line.points.push_back({x0, fromY + (toY - fromY) * float(i) / 8.0f, 6.0f});
        line.normals.push_back({0, 0, 1});
    }
    return line;
}

double area(const TriMesh& mesh, const std::vector<std::uint32_t>& triangles)
{
    double sum = 0.0;
    for (const std::uint32_t t : triangles) {
        sum += 0.5 * glm::length(glm::dvec3(triangleAreaNormal(mesh, t)));
    }
    return sum;
}

std::vector<std::uint32_t> allTriangles(const TriMesh& mesh)
{
    std::vector<std::uint32_t> all(mesh.triangles.size());
    for (std::uint32_t t = 0; t < all.size(); ++t) {
        all[t] = t;
    }
    return all;
}

// The volume a piece's triangles enclose with the flat cap they leave open,
// seen from a point on the cap's plane: the cap adds nothing from there, so
// this is the piece's volume when its triangles are all there, turning outward.
double volumeFrom(const TriMesh& mesh, const std::vector<std::uint32_t>& triangles, const glm::dvec3& onCap)
{
    double sum = 0.0;
    for (const std::uint32_t t : triangles) {
        const glm::dvec3 a = glm::dvec3(mesh.positions[mesh.triangles[t][0]]) - onCap;
        const glm::dvec3 b = glm::dvec3(mesh.positions[mesh.triangles[t][1]]) - onCap;
        const glm::dvec3 c = glm::dvec3(mesh.positions[mesh.triangles[t][2]]) - onCap;
        sum += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return sum;
}

// The edges of the triangles used by one triangle only, each as its two ends.
std::vector<std::pair<glm::vec3, glm::vec3>> openEdges(const TriMesh& mesh, const std::vector<std::uint32_t>& triangles)
{
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const std::uint32_t t : triangles) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    }
    std::vector<std::pair<glm::vec3, glm::vec3>> open;
    for (const auto& [edge, count] : uses) {
        if (count == 1) {
            open.emplace_back(mesh.positions[edge.first], mesh.positions[edge.second]);
        }
    }
    return open;
}

} // namespace

TEST_CASE("a line drawn across a bar cuts it in two along the plane the line sweeps through it")
{
    const auto bar = barSurface();
    REQUIRE(findFragments(bar->mesh()).size() == 1);
    const float x0 = 0.3f; // off the grid of the bar's vertices
    const CutLine line = lineAcrossTop(x0, -4.0f, 4.0f); // stops short of the sides: the cut goes on past its ends
    auto cut = cutAlongLines(*bar, std::span(&line, 1));
    REQUIRE(cut);
    const std::vector<Fragment> pieces = findFragments(*cut);
    REQUIRE(pieces.size() == 2);

    // The surface is all there, split where it crosses x = x0, nothing more.
    CHECK(area(*cut, allTriangles(*cut)) == doctest::Approx(area(bar->mesh(), allTriangles(bar->mesh()))).epsilon(1e-5));
    for (const Fragment& piece : pieces) {
        const bool left = piece.centre.x < x0;
        for (const std::uint32_t t : piece.triangles) {
            for (int k = 0; k < 3; ++k) {
                const float x = cut->positions[cut->triangles[t][k]].x;
                CHECK((left ? x <= x0 + 1e-4f : x >= x0 - 1e-4f));
            }
        }
        // Open only at the cut: a loop around the bar's section (2 (10 + 6) mm) on the plane.
        double loop = 0.0;
        for (const auto& [a, b] : openEdges(*cut, piece.triangles)) {
            CHECK(std::abs(a.x - x0) < 1e-4f);
            CHECK(std::abs(b.x - x0) < 1e-4f);
            loop += glm::length(b - a);
        }
        CHECK(loop == doctest::Approx(32.0).epsilon(1e-4));
        // Outward and whole: 10 x 6 times the piece's length, seen from the cut's plane.
        const double length = left ? x0 + 20.0 : 20.0 - x0;
        CHECK(volumeFrom(*cut, piece.triangles, {x0, 0.0, 3.0}) == doctest::Approx(60.0 * length).epsilon(1e-5));
    }
}

TEST_CASE("a line that does not reach across the bone leaves it whole, with no slit")
{
    const auto bar = barSurface();
    const CutLine line = lineAcrossTop(0.3f, -1.0f, 1.0f);
    auto cut = cutAlongLines(*bar, std::span(&line, 1));
    REQUIRE(cut);
    CHECK(cut->triangles.size() == bar->mesh().triangles.size());
    CHECK(findFragments(*cut).size() == 1);
    CHECK(openEdges(*cut, allTriangles(*cut)).empty());
}

TEST_CASE("a line over half a rod's round section, top to bottom, cuts it round on the line's plane")
{
    // A rod along x of radius 6: like a bone's body drawn across from its ridge
    // to its lower border on one side, where the normals turn through 180 degrees.
    constexpr float radius = 6.0f;
    constexpr int segments = 128;
    auto rod = Surface::build(std::make_shared<const TriMesh>(
        test::cylinderMesh({1.0f, 0.0f, 0.0f}, radius, 60.0f, segments)));
    REQUIRE(rod);
    const float x0 = 0.3f;
    CutLine line;
    for (int i = 0; i <= 24; ++i) {
        const float angle = float(std::numbers::pi) * (0.5f + float(i) / 24.0f); // top, round -y, to the bottom
        const glm::vec3 normal{0.0f, std::cos(angle), std::sin(angle)};
        line.points.push_back(glm::vec3(x0, 0.0f, 0.0f) + radius * normal);
        line.normals.push_back(normal);
    }
    auto cut = cutAlongLines(**rod, std::span(&line, 1));
    REQUIRE(cut);
    const std::vector<Fragment> pieces = findFragments(*cut);
    REQUIRE(pieces.size() == 2);
    for (const Fragment& piece : pieces) {
        // Open only at x = x0, in one loop round the whole section (its polygon's perimeter).
        double loop = 0.0;
        for (const auto& [a, b] : openEdges(*cut, piece.triangles)) {
            CHECK(std::abs(a.x - x0) < 1e-4f);
            CHECK(std::abs(b.x - x0) < 1e-4f);
            loop += glm::length(b - a);
        }
        CHECK(loop == doctest::Approx(2.0 * segments * radius * std::sin(std::numbers::pi / segments)).epsilon(1e-3));
        CHECK((piece.centre.x < x0 ? piece.box.max.x : piece.box.min.x) == doctest::Approx(x0).epsilon(1e-4));
    }
}

TEST_CASE("a line with a bend cuts along both its stretches, and two lines cut the bar in three")
{
    const auto bar = barSurface();
    CutLine bent;
    // Bent by 4 mm, far more than a plane through it would miss it by (kPlanarLineMm): swept as a ribbon.
    bent.points = {{-3.1f, -4.0f, 6.0f}, {0.9f, 0.3f, 6.0f}, {-3.1f, 4.0f, 6.0f}};
    bent.normals.assign(3, glm::vec3(0, 0, 1));
    const std::vector<CutLine> lines{bent, lineAcrossTop(7.3f, 4.0f, -4.0f)};
    auto cut = cutAlongLines(*bar, lines);
    REQUIRE(cut);
    const std::vector<Fragment> pieces = findFragments(*cut);
    REQUIRE(pieces.size() == 3);
    CHECK(area(*cut, allTriangles(*cut)) == doctest::Approx(area(bar->mesh(), allTriangles(bar->mesh()))).epsilon(1e-5));
    // The middle piece lies between the bent cut and the straight one at x = 7.3.
    const Fragment& middle = *std::find_if(pieces.begin(), pieces.end(), [](const Fragment& f) {
        return f.box.min.x > -5.0f && f.box.max.x < 8.0f;
    });
    // The bent cut meets the bar's sides (y = -5, 5) where its end stretches,
    // run on, do: the steeper one, from the bend to (-3.1, 4), the farther out.
    CHECK(middle.box.min.x == doctest::Approx(-3.1f - 4.0f / 3.7f).epsilon(1e-4));
    CHECK(middle.box.max.x == doctest::Approx(7.3f).epsilon(1e-4));
}

TEST_CASE("a cut line is checked: two points apart, a normal for each")
{
    const auto bar = barSurface();
    CutLine one{{{0, 0, 6}}, {{0, 0, 1}}};
    auto single = cutAlongLines(*bar, std::span(&one, 1));
    REQUIRE_FALSE(single);
    CHECK(single.error().find("cut line 1: needs two points apart") != std::string::npos);
    CutLine missing{{{0, -4, 6}, {0, 4, 6}}, {{0, 0, 1}}};
    auto unmatched = cutAlongLines(*bar, std::span(&missing, 1));
    REQUIRE_FALSE(unmatched);
    CHECK(unmatched.error().find("has 2 points but 1 normals") != std::string::npos);
}

} // namespace platefit
