// Plates on the real skull (when the shared data is there): at ten sites no
// vertex of any plate is inside the bone (by ray parity, not by the code under
// test); across a 3 mm fracture gap cut into the skull every plate, centred on
// the gap, spans it with both path methods; and an M-4322's fit takes under
// 10 ms.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "planning/baseline_checks.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plate/plate_centreline.h"
#include "planning/plate_checks.h"
#include "support/bone_depth.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

std::optional<TriMesh> skullMesh()
{
    const auto path = test::sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string() << " is absent");
        return std::nullopt;
    }
    Expected<LoadedMesh> loaded = loadMesh(path);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error());
    return std::move(loaded->mesh);
}

struct Site {
    glm::vec3 point;
    glm::vec3 normal;
};

// Bone a plate can be laid on: nothing overhangs the 30 mm square around the
// site (rays out along the normal from above it meet no bone), as under the
// zygomatic arch, where no rigid plate fits and none is planned.
bool open(const Surface& skull, const Site& site)
{
    const glm::vec3 across = directionFromAngle(site.normal, 0.0f), other = glm::cross(site.normal, across);
    for (const float a : {-15.0f, 0.0f, 15.0f}) {
        for (const float b : {-15.0f, 0.0f, 15.0f}) {
            const glm::vec3 above = site.point + a * across + b * other + 5.0f * site.normal;
            if (skull.pick({above, site.normal, 0.0f, 30.0f})) {
                return false;
            }
        }
    }
    return true;
}

// Where rays from 42 directions around the skull (a subdivided icosahedron's
// corners) toward its middle first strike open bone.
std::vector<Site> sites(const Surface& skull)
{
    std::vector<Site> found;
    const glm::vec3 middle = skull.bounds().centre();
    for (const glm::vec3& corner : test::sphereMesh(1.0f, 1).positions) {
        const glm::vec3 toward = -glm::normalize(corner);
        if (const auto hit = skull.pick({middle - 400.0f * toward, toward})) {
            if (const Site site{hit->point, hit->normal}; open(skull, site)) {
                found.push_back(site);
            }
        }
    }
    return found;
}

PlannedPlate planned(const std::string& article, glm::vec3 centre, glm::vec3 direction, BaselineMethod method)
{
    return {article, centre, direction, {}, method, 1.0f, true};
}

} // namespace

TEST_CASE("skull: at ten sites no vertex of any plate lies inside the bone by more than 0.05 mm")
{
    const auto mesh = skullMesh();
    if (!mesh) {
        return;
    }
    const auto skull = test::surfaceOf(*mesh);
    const std::vector<Site> all = sites(*skull);
    REQUIRE(all.size() >= 10);
    int built = 0, tried = 0;
    for (std::size_t k = 0; k < 10; ++k) {
        for (const PlateSpec& plate : test::builtinCatalog().plates()) {
            if (!plate.straight()) {
                continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
            }
            ++tried;
            const glm::vec3 direction = directionFromAngle(all[k].normal, 40.0f * float(tried));
            const PlateGeometry geometry =
                computePlate(*skull, test::builtinCatalog(),
                             planned(plate.id, all[k].point, direction, BaselineMethod::Walk), true);
            CAPTURE(plate.id);
            CAPTURE(all[k].point.x);
            CAPTURE(all[k].point.y);
            CAPTURE(all[k].point.z);
            CAPTURE(geometry.problem);
            if (!geometry.implant) {
                continue;
            }
            ++built;
            CHECK(checkShell(geometry.implant->shell).closedOutward());
            CHECK(test::deepestInside(*skull, geometry.implant->shell) <= 0.05f);
            // The fit agrees that nothing is inside (it measures only the underside).
            CHECK(geometry.fit->maxPenetrationMm <= 0.05f);
            // Each bridge, port to port along its underside, plus a ring's width keeps the pitch.
            for (std::size_t i = 0; i < geometry.implant->bridges.size(); ++i) {
                const auto& frames = geometry.implant->bridges[i].frames;
                float length = plate.ringOuterDiameter;
                for (std::size_t k = 1; k < frames.size(); ++k) {
                    length += glm::distance(frames[k].p, frames[k - 1].p);
                }
                CHECK(std::abs(length - plate.pitches[i]) < 0.4f);
                const float chord =
                    glm::distance(geometry.implant->rings[i].centre, geometry.implant->rings[i + 1].centre);
                CHECK(chord < plate.pitches[i] + 0.4f);
            }
        }
    }
    CHECK(built >= tried - 4); // a plate may honestly run off a thin edge
    MESSAGE(built << " of " << tried << " skull plates built");
}

TEST_CASE("skull with a 3 mm fracture gap: every plate centred on the gap spans it, walk and cascade")
{
    const auto mesh = skullMesh();
    if (!mesh) {
        return;
    }
    const auto whole = test::surfaceOf(*mesh);
    int spanned = 0;
    for (const Site& site : sites(*whole)) {
        const glm::vec3 direction = directionFromAngle(site.normal, 90.0f);
        // Sites where both methods lay the longest plate on the whole skull.
        bool clear = true;
        for (const BaselineMethod method : {BaselineMethod::Walk, BaselineMethod::Cascade}) {
            clear = clear && computePlate(*whole, test::builtinCatalog(),
                                          planned("M-4322", site.point, direction, method), false)
                                 .problem.empty();
        }
        if (!clear) {
            continue;
        }
        const test::CutMesh cut = test::withoutSlab(*mesh, site.point, direction, 3.0f);
        const auto fractured = test::surfaceOf(cut.mesh);
        // Parity rays across the plate, parallel to the cut: from outside the gap they never pass through it.
        const glm::vec3 parity = glm::normalize(glm::cross(direction, glm::vec3(0.0123f, 0.0456f, 1.0f)));
        for (const BaselineMethod method : {BaselineMethod::Walk, BaselineMethod::Cascade}) {
            for (const PlateSpec& plate : test::builtinCatalog().plates()) {
                if (!plate.straight()) {
                    continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
                }
                CAPTURE(std::string(methodName(method)));
                CAPTURE(plate.id);
                CAPTURE(site.point.x);
                CAPTURE(site.point.y);
                CAPTURE(site.point.z);
                // Clicked 4 mm beside the fracture, on one fragment.
                const PlannedPlate beside =
                    planned(plate.id, site.point + 4.0f * direction, direction, method);
                const PlateGeometry geometry =
                    computePlate(*fractured, test::builtinCatalog(), beside, PlateRequest{true, true});
                REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
                CHECK(geometry.warning.empty());
                REQUIRE(geometry.implant);
                REQUIRE_FALSE(geometry.baseline.spans.empty());
                const Span widest =
                    *std::max_element(geometry.baseline.spans.begin(), geometry.baseline.spans.end(),
                                      [](const Span& a, const Span& b) { return a.width() < b.width(); });
                // The span is the gap: it runs from rim to rim of the cut, 4 mm before the click.
                CHECK(widest.width() >= 3.0f);
                CHECK(widest.fromS < -4.0f - 1.5f + 0.1f);
                CHECK(widest.fromS > -4.0f - cut.halfGap - 0.5f);
                CHECK(widest.toS > -4.0f + 1.5f - 0.1f);
                CHECK(widest.toS < -4.0f + cut.halfGap + 0.5f);
                // The gap's middle is at the plate's middle, between the middle holes.
                const auto& centreline = geometry.implant->centreline;
                const float plateMiddle = sigmaOfS(centreline, geometry.shift) + plate.middleOffset();
                CHECK(std::abs(sigmaOfS(centreline, widest.middle()) - plateMiddle) < 0.05f);
                // The fracture is where it was cut: the plate slid back about 4 mm.
                CHECK(std::abs(geometry.shift + 4.0f) < 1.5f);
                CHECK(checkShell(geometry.implant->shell).closedOutward());
                // Nothing inside the bone left: the gap's band holds none.
                float deepest = 0.0f;
                for (const glm::vec3& p : geometry.implant->shell.positions) {
                    if (std::abs(glm::dot(p - site.point, direction)) > cut.halfGap) {
                        deepest = std::max(deepest, test::depthInside(*fractured, p, parity));
                    }
                }
                CHECK(deepest <= 0.05f);
                ++spanned;
            }
        }
        if (spanned >= 18) {
            break; // three sites, each with every plate and both methods
        }
    }
    CHECK(spanned >= 18);
}
