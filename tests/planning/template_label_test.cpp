// A template's plates' numbers engraved in its side wall: seven-segment
// strokes, each a rectangle of its own; on the sphere, the pockets measured
// from the shell: as many as the strokes of the number (7 for "12", 8 for
// "1-2"), 0.5 mm deep behind the wall, reading left to right from outside,
// and the shell still one closed 2-manifold that does not cross itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mesh/disjoint_sets.h"
#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"
#include "planning/template/seven_segment.h"
#include "planning/template_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

bool overlap(const SegmentRect& a, const SegmentRect& b, float gap)
{
    return a.min.x < b.max.x + gap && b.min.x < a.max.x + gap && a.min.y < b.max.y + gap &&
           b.min.y < a.max.y + gap;
}

// The edges of the base's outline seen along up: edges of one base triangle only.
std::vector<std::pair<glm::vec3, glm::vec3>> baseOutline(const TemplateSolid& solid)
{
    auto onBase = [&](std::uint32_t v) {
        return std::abs(glm::dot(solid.mesh.positions[v], solid.up) - solid.baseLevel) < 1e-3f;
    };
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const glm::uvec3& t : solid.mesh.triangles) {
        if (onBase(t.x) && onBase(t.y) && onBase(t.z)) {
            for (int i = 0; i < 3; ++i) {
                ++edges[{std::min(t[i], t[(i + 1) % 3]), std::max(t[i], t[(i + 1) % 3])}];
            }
        }
    }
    std::vector<std::pair<glm::vec3, glm::vec3>> outline;
    for (const auto& [edge, count] : edges) {
        if (count == 1) {
            outline.push_back({solid.mesh.positions[edge.first], solid.mesh.positions[edge.second]});
        }
    }
    return outline;
}

// How far p is from the base's outline, seen along up.
float fromOutline(const std::vector<std::pair<glm::vec3, glm::vec3>>& outline, const glm::vec3& up,
                  glm::vec3 p)
{
    float nearest = 1e9f;
    for (auto [a, b] : outline) {
        const glm::vec3 q = p - glm::dot(p - a, up) * up; // p dropped onto the base plane
        const glm::vec3 ab = b - a;
        const float t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
        nearest = std::min(nearest, glm::length(q - (a + t * ab)));
    }
    return nearest;
}

struct Pocket {
    glm::vec3 middle{0.0f};
    std::size_t corners = 0;
};

// The label's pockets measured: its vertices off the wall by the relief,
// grouped by the triangles joining them.
struct MeasuredLabel {
    std::vector<Pocket> pockets;
    float depth = 0.0f; // the mean distance of those behind the wall from the base's outline, seen along up
    glm::vec3 outward{0.0f}; // along the edges from those behind it to those on it
};

MeasuredLabel measureLabel(const TemplateSolid& solid)
{
    REQUIRE(solid.label);
    const auto outline = baseOutline(solid);
    std::map<std::uint32_t, bool> behind; // the label's vertices: behind the wall or on it
    double depthSum = 0.0;
    for (std::size_t t = solid.label->first; t < solid.label->end; ++t) {
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t v = solid.mesh.triangles[t][i];
            const float off = fromOutline(outline, solid.up, solid.mesh.positions[v]);
            const bool isBehind = off > 0.25f;
            CHECK((isBehind ? std::abs(off - kLabelDepthMm) < 0.1f : off < 0.05f));
            if (isBehind && behind.count(v) == 0) {
                depthSum += off;
            }
            behind[v] = isBehind;
        }
    }
    // The pockets: the vertices behind the wall, grouped by the triangles
    // they share; the outward direction from them to the vertices of the
    // wall they are joined to.
    DisjointSets groups(solid.mesh.positions.size());
    glm::dvec3 across(0.0);
    for (std::size_t t = solid.label->first; t < solid.label->end; ++t) {
        const glm::uvec3 c = solid.mesh.triangles[t];
        if (behind[c.x] && behind[c.y] && behind[c.z]) {
            groups.unite(c.x, c.y);
            groups.unite(c.x, c.z);
        }
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = c[i], b = c[(i + 1) % 3];
            if (behind[a] != behind[b]) {
                across += glm::dvec3(solid.mesh.positions[behind[a] ? b : a] -
                                     solid.mesh.positions[behind[a] ? a : b]);
            }
        }
    }
    std::map<std::uint32_t, Pocket> pockets;
    for (const auto& [v, isBehind] : behind) {
        if (isBehind) {
            Pocket& pocket = pockets[groups.find(v)];
            pocket.middle += solid.mesh.positions[v];
            ++pocket.corners;
        }
    }
    MeasuredLabel measured;
    for (auto& [root, pocket] : pockets) {
        pocket.middle /= float(pocket.corners);
        measured.pockets.push_back(pocket);
    }
    std::size_t behindCount = 0;
    for (const Pocket& pocket : measured.pockets) {
        behindCount += pocket.corners;
    }
    measured.depth = float(depthSum / double(behindCount));
    measured.outward = glm::vec3(glm::normalize(across));
    return measured;
}

} // namespace

TEST_CASE("seven-segment numbers: the strokes a display lights, apart from each other")
{
    CHECK(plateNumbersText({1}) == "1");
    CHECK(plateNumbersText({1, 2, 12}) == "1-2-12");
    const std::map<std::string, std::size_t> strokes{{"12", 7}, {"1-2", 8}, {"8", 7}, {"0123456789", 49}};
    for (const auto& [text, count] : strokes) {
        CAPTURE(text);
        const auto rects = sevenSegmentText(text);
        CHECK(rects.size() == count);
        for (std::size_t i = 0; i < rects.size(); ++i) {
            CHECK(rects[i].min.x >= 0.0f);
            CHECK(rects[i].min.y >= 0.0f);
            CHECK(rects[i].max.x <= sevenSegmentWidth(text) + 1e-5f);
            CHECK(rects[i].max.y <= kDigitHeightMm + 1e-5f);
            CHECK(rects[i].max.x - rects[i].min.x >= kSegmentStrokeMm - 1e-5f);
            for (std::size_t j = i + 1; j < rects.size(); ++j) {
                CHECK_FALSE(overlap(rects[i], rects[j], 0.5f * kSegmentGapMm));
            }
        }
    }
    CHECK(sevenSegmentText("1a").empty());
}

TEST_CASE("a template's number is engraved 0.5 mm deep in its side wall, one pocket per stroke")
{
    constexpr float kRadius = 50.0f;
    const auto sphere = test::surfaceOf(test::sphereMesh(kRadius, 6));
    const std::vector<PlannedPlate> planned{
        {"M-4138", {0.0f, 0.0f, kRadius}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, true},
        {"M-4138",
         {0.0f, 10.0f, std::sqrt(kRadius * kRadius - 100.0f)},
         {1.0f, 0.0f, 0.0f},
         {},
         BaselineMethod::Walk,
         1.0f,
         true}};
    const auto built = test::buildPlatesFor(*sphere, planned);
    struct Case {
        std::vector<std::size_t> numbers;
        std::string text;
        std::size_t strokes;
    };
    for (const Case& one : {Case{{12}, "12", 7}, Case{{1, 2}, "1-2", 8}}) {
        CAPTURE(one.text);
        std::vector<TemplatePlate> plates;
        for (std::size_t i = 0; i < one.numbers.size(); ++i) {
            plates.push_back({one.numbers[i], test::builtinCatalog().find("M-4138"), &*built[i].implant});
        }
        const auto templates = buildTemplates(*sphere, plates, {6.0f, 3.0f, true});
        REQUIRE_MESSAGE(templates.ok(), templates.error());
        REQUIRE(templates->size() == 1);
        const TemplateSolid& solid = (*templates)[0].solid;
        test::checkPrintable(solid.mesh);
        REQUIRE(solid.label);
        CHECK(solid.label->text == one.text);
        const MeasuredLabel label = measureLabel(solid);
        CHECK(label.pockets.size() == one.strokes);
        CHECK(label.depth == doctest::Approx(kLabelDepthMm).epsilon(0.05));
        // Across the wall: level with the base.
        CHECK(std::abs(glm::dot(label.outward, solid.up)) < 0.01f);
        for (const Pocket& pocket : label.pockets) {
            CHECK(pocket.corners == 4);
        }
        // Read from outside, left to right: the first character is a 1 (two
        // strokes one above the other at the right of its box) or, for "1-2",
        // too; its strokes are the two leftmost.
        const glm::vec3 right = glm::cross(solid.up, label.outward);
        std::vector<Pocket> byX = label.pockets;
        std::sort(byX.begin(), byX.end(), [&](const Pocket& a, const Pocket& b) {
            return glm::dot(a.middle, right) < glm::dot(b.middle, right);
        });
        CHECK(std::abs(glm::dot(byX[0].middle - byX[1].middle, right)) < 0.05f);
        CHECK(std::abs(glm::dot(byX[0].middle - byX[1].middle, solid.up)) > 0.4f * kDigitHeightMm);
        CHECK(glm::dot(byX[2].middle - byX[1].middle, right) > kDigitSpacingMm);
    }
}

TEST_CASE("a shared template on the skull keeps its label with pilot holes (once lost with --holes)")
{
    const auto bone = test::templateSkull();
    if (!bone) {
        return;
    }
    // Two M-4322 on the upper face, turned 45 degrees, 12 mm apart (a site
    // of template_sites_test): their regions touch, so they share one
    // template, labelled "1-2". With pilot holes, a hole's cut to the base's
    // outline once met a triangle of the label's wall lying in the base's
    // plane, and the label was left out.
    const glm::vec3 out = glm::normalize(glm::vec3(0.0f, -1.0f, 1.0f));
    const auto site = bone->pick({bone->bounds().centre() + bone->bounds().diagonal() * out, -out});
    REQUIRE(site);
    const PlannedPlate first{"M-4322", site->point, directionFromAngle(site->normal, 45.0f), {},
                             BaselineMethod::Walk, 1.0f, true};
    const glm::vec3 across = glm::normalize(glm::cross(site->normal, first.direction));
    const auto beside =
        bone->pick({site->point + 12.0f * across + 20.0f * site->normal, -site->normal, 0.0f, 40.0f});
    REQUIRE(beside);
    PlannedPlate second = first;
    second.centre = beside->point;
    second.direction =
        glm::normalize(first.direction - glm::dot(first.direction, beside->normal) * beside->normal);
    const std::vector<PlannedPlate> planned{first, second};
    const auto built = test::buildPlatesFor(*bone, planned);
    const std::size_t rings = built[0].implant->rings.size() + built[1].implant->rings.size();
    for (const bool holes : {false, true}) {
        CAPTURE(holes);
        const auto templates = test::templatesOf(*bone, planned, built, {6.0f, 3.0f, holes});
        REQUIRE(templates.size() == 1);
        const TemplateSolid& solid = templates[0].solid;
        test::checkPrintable(solid.mesh);
        CHECK(solid.pilotHoles.size() == (holes ? rings : 0u));
        REQUIRE(solid.label);
        CHECK(solid.label->text == "1-2");
        // Measured from the shell: each of the 8 strokes of "1-2" is a
        // pocket whose 4 side edges run 0.5 mm into the solid, level with
        // the base (the wall here is not flat enough for the outline's
        // distances the sphere's label is measured by).
        std::set<std::pair<std::uint32_t, std::uint32_t>> sides;
        for (std::size_t t = solid.label->first; t < solid.label->end; ++t) {
            for (int i = 0; i < 3; ++i) {
                const std::uint32_t a = solid.mesh.triangles[t][i], b = solid.mesh.triangles[t][(i + 1) % 3];
                const glm::vec3 edge = solid.mesh.positions[b] - solid.mesh.positions[a];
                if (std::abs(glm::length(edge) - kLabelDepthMm) < 0.01f &&
                    std::abs(glm::dot(glm::normalize(edge), solid.up)) < 0.01f &&
                    std::abs(glm::dot(glm::normalize(edge), solid.label->outward)) > 0.999f) {
                    sides.insert({std::min(a, b), std::max(a, b)});
                }
            }
        }
        CHECK(sides.size() == 4 * 8);
        CHECK(solid.label->pockets == 8);
    }
}
