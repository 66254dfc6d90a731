// The skull split along fracture lines drawn on it as a surgeon would: two
// lines across the right half of the mandible, 5 mm apart (at y = -40 and
// -35 mm), each from its upper border over its outer face to its lower
// border, cut the stretch of bone between them free. (The skull is one piece:
// its mandible joins the rest at the teeth and the joints, so one line alone
// cuts round the bone but frees nothing.)
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>

#include "planning/fracture/fracture_plates.h"
#include "planning/fracture/planned_bone.h"
#include "planning/fragments/fragments.h"
#include "support/test_files.h"

namespace platefit {

namespace {

// The path limit the lines are traced with (the catalog's).
constexpr float kMaxSpanMm = 10.0f;

// A line across the right mandible at y (mm), through points (x, z) of its
// outer face read off its section there, from its upper border to its lower.
PlannedFracture acrossMandible(float y, std::initializer_list<glm::vec2> face)
{
    PlannedFracture line{{}, true};
    for (const glm::vec2& p : face) {
        line.points.push_back({p.x, y, p.y});
    }
    return line;
}

// The test skull, read; none when it is absent.
std::optional<Bone> skullBone()
{
    const auto path = test::sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        return std::nullopt;
    }
    auto bone = loadBone({path});
    REQUIRE_MESSAGE(bone, (bone ? "" : bone.error()));
    return std::move(*bone);
}

} // namespace

TEST_CASE("skull: two lines across the mandible cut the bone between them free, along their planes")
{
    const std::optional<Bone> scanned = skullBone();
    if (!scanned) {
        MESSAGE("skipped: skull_yahoo.stl is absent");
        return;
    }
    REQUIRE(findFragments(scanned->mesh()).size() == 1);
    const std::vector<PlannedFracture> lines{
        acrossMandible(-40.0f, {{-28.2f, -62.0f}, {-37.5f, -84.0f}, {-34.0f, -96.0f}}),
        acrossMandible(-35.0f, {{-41.2f, -28.6f}, {-40.4f, -55.0f}, {-39.1f, -75.0f}, {-37.6f, -93.3f}})};
    auto split = splitBone(*scanned, lines, kMaxSpanMm);
    REQUIRE_MESSAGE(split, (split ? "" : split.error()));
    const TriMesh& mesh = split->mesh();
    const std::vector<Fragment> pieces = findFragments(mesh);
    REQUIRE(pieces.size() == 2);

    // The piece cut free is the bone between the lines, on the right (-x),
    // from its upper border to its lower (the lines are traced on the bone,
    // so the second leans back as it rises up the ramus).
    const Fragment& cutFree = pieces[1];
    CHECK(cutFree.box.min.y > -40.0f - 2.0f);
    CHECK(cutFree.box.max.y < -25.0f);
    CHECK(cutFree.box.max.x < -15.0f);
    CHECK(cutFree.box.min.z < -90.0f);

    // Nothing of the surface is lost: the cut only splits triangles.
    double before = 0.0, after = 0.0;
    for (std::uint32_t t = 0; t < scanned->mesh().triangles.size(); ++t) {
        before += 0.5 * glm::length(glm::dvec3(triangleAreaNormal(scanned->mesh(), t)));
    }
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        after += 0.5 * glm::length(glm::dvec3(triangleAreaNormal(mesh, t)));
    }
    CHECK(after == doctest::Approx(before).epsilon(1e-5));

    // The piece is open only at the two cuts: two closed loops (every open
    // edge's ends each meet two open edges), each flat (the plane of the line
    // it was cut along) and running along its line: the traced line lies
    // within the tolerance of the loop's plane, and the loop comes that close to it.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (const std::uint32_t t : cutFree.triangles) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    }
    std::map<std::uint32_t, std::vector<std::uint32_t>> openAt;
    for (const auto& [edge, count] : uses) {
        if (count == 1) {
            openAt[edge.first].push_back(edge.second);
            openAt[edge.second].push_back(edge.first);
        }
    }
    std::vector<std::vector<glm::vec3>> loops;
    std::set<std::uint32_t> visited;
    for (const auto& [start, ends] : openAt) {
        CHECK(ends.size() == 2);
        if (visited.contains(start)) {
            continue;
        }
        std::vector<glm::vec3>& loop = loops.emplace_back();
        for (std::vector<std::uint32_t> next{start}; !next.empty();) {
            const std::uint32_t v = next.back();
            next.pop_back();
            if (visited.insert(v).second) {
                loop.push_back(mesh.positions[v]);
                next.insert(next.end(), openAt[v].begin(), openAt[v].end());
            }
        }
    }
    REQUIRE(loops.size() == 2);
    auto traced = traceFractures(*scanned->surface, lines, kMaxSpanMm);
    REQUIRE(traced);
    constexpr float kPlanarLineMm = 1.5f;
    for (const std::vector<glm::vec3>& loop : loops) {
        REQUIRE(loop.size() > 10);
        // The loop's plane through three of its points far apart.
        const glm::vec3 a = loop[0];
        const glm::vec3 b = *std::max_element(loop.begin(), loop.end(), [&](const glm::vec3& p, const glm::vec3& q) {
            return glm::length(p - a) < glm::length(q - a);
        });
        const glm::vec3 c = *std::max_element(loop.begin(), loop.end(), [&](const glm::vec3& p, const glm::vec3& q) {
            return glm::length(glm::cross(p - a, b - a)) < glm::length(glm::cross(q - a, b - a));
        });
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        for (const glm::vec3& p : loop) {
            CHECK(std::abs(glm::dot(p - a, normal)) < 1e-3f);
        }
        const auto along = [&](const FractureLine& line) {
            float farthest = 0.0f, nearest = 1e9f;
            for (const BaselineSample& sample : line.path) {
                farthest = std::max(farthest, std::abs(glm::dot(sample.p - a, normal)));
                for (const glm::vec3& p : loop) {
                    nearest = std::min(nearest, glm::length(p - sample.p));
                }
            }
            return farthest <= kPlanarLineMm && nearest <= kPlanarLineMm;
        };
        CHECK((along((*traced)[0]) || along((*traced)[1])));
    }
}

TEST_CASE("skull: lines across the zygomatic arch, whose section this model joins to the skull's, leave no sliver")
{
    const std::optional<Bone> scanned = skullBone();
    if (!scanned) {
        MESSAGE("skipped: skull_yahoo.stl is absent");
        return;
    }
    // The plane of each line meets the arch in one loop with the temporal bone
    // behind it, which the line does not cross: the ribbon is swept instead,
    // and whatever it cuts is a cut along the line, never a small loop of its
    // own deep in the bone (these two made pieces of 18 and 5 triangles so).
    const std::vector<PlannedFracture> lines{
        {{{-63.8f, -15.0f, -4.4f}, {-67.1f, -15.0f, -9.7f}, {-62.7f, -15.0f, -18.6f}}, true},
        {{{-63.1f, -5.0f, -4.0f}, {-64.6f, -5.0f, -8.7f}, {-59.7f, -5.0f, -17.4f}}, true}};
    auto split = splitBone(*scanned, lines, kMaxSpanMm);
    REQUIRE_MESSAGE(split, (split ? "" : split.error()));
    for (const Fragment& piece : findFragments(split->mesh())) {
        CHECK(piece.triangles.size() > 1000);
    }
}

} // namespace platefit
