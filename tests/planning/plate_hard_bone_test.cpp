// The crack and the corner of issue 20, plate by plate. Across a 2 mm crack
// 5 mm deep whose walls overhang, a plate spans the crack: its rings a pitch
// apart, nothing of it inside the bone (by ray parity, not by the code under
// test), a span reported over the crack. Across an 80 or 110 deg concave corner
// it does not fold, and it stands off the corner by at least what its bars'
// stiffness allows, a gap the fit measures and the verdict names.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "planning/bone/bone.h"
#include "planning/fit/detail/plate_spans.h"
#include "planning/plate/plate_invariants.h"
#include "planning/plate_checks.h"
#include "planning/plate_property.h"
#include "support/bone_depth.h"
#include "support/hard_bones.h"

using namespace platefit;

namespace {

// The hard bone as `platefit place --mesh` opens it (its STL in test-output).
test::PropertyBone hardBone(const std::string& name)
{
    for (const test::HardBone& hard : test::hardBones()) {
        if (hard.name == name) {
            const std::string path = std::filesystem::canonical(test::writeHardBone(hard)).string();
            const Expected<Bone> bone = loadBone(SurfaceSource{path});
            REQUIRE_MESSAGE(bone.ok(), (bone.ok() ? "" : bone.error()));
            return {name, "--mesh " + path, bone->surface};
        }
    }
    FAIL("no hard bone " << name);
    throw std::logic_error("unreachable");
}

struct Built {
    PlateGeometry geometry;
    std::string command; // to rebuild it by hand
};

// The plate with its centre planned at `point` (snapped to the bone) and aimed
// along `toward` (projected onto the tangent plane there).
Built build(const test::PropertyBone& bone, const std::string& article, glm::vec3 point, glm::vec3 toward)
{
    const auto placed = placeOnSurface(*bone.surface, point, toward);
    REQUIRE_MESSAGE(placed.ok(), (placed.ok() ? "" : placed.error()));
    test::Placed record;
    record.id = article;
    record.site = {placed->centre, placed->normal};
    record.angleDeg = angleOfDirection(placed->normal, placed->direction);
    PlannedPlate planned;
    planned.id = article;
    planned.centre = placed->centre;
    planned.direction = placed->direction;
    planned.kept = true;
    return {computePlate(*bone.surface, test::builtinCatalog(), planned, PlateRequest{true, false}),
            test::placeCommand(bone, record)};
}

// Built, and a physical plate: the pipeline's invariants and the test's own.
void checkPhysical(const PlateSpec& plate, const PlateGeometry& geometry)
{
    REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
    REQUIRE(geometry.implant);
    REQUIRE(geometry.fit);
    const auto broken = checkPlateInvariants(plate, *geometry.implant);
    CHECK_MESSAGE(!broken,
                  (broken ? std::string(invariantName(broken->invariant)) + ": " + broken->message : ""));
    const auto own = test::ownChecks(plate, *geometry.implant);
    CHECK_MESSAGE(!own, (own ? own->first + ": " + own->second : ""));
}

} // namespace

TEST_CASE("crack: a plate across a 2 mm crack 5 mm deep with overhanging walls spans it, its rings at the "
          "pitch and nothing of it inside the bone, the crack a span and not a gap")
{
    const test::PropertyBone bone = hardBone("crack_2mm");
    test::CrackedSphere crack;
    crack.width = 2.0f;
    for (const PlateSpec& plate : test::builtinCatalog().plates()) {
        if (!plate.straight()) {
            continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
        }
        // The centre on the sphere 3 mm (a hole over the crack) and 6 mm (a bar
        // over it) above the crack's middle, the plate aimed across it.
        for (const float above : {3.0f, 6.0f}) {
            const float polar = 0.5f * std::numbers::pi_v<float> - above / crack.radius;
            const glm::vec3 centre = crack.radius * glm::vec3(std::sin(polar), 0.0f, std::cos(polar));
            const Built built = build(bone, plate.id, centre, {0.0f, 0.0f, -1.0f});
            CAPTURE(built.command);
            checkPhysical(plate, built.geometry);
            if (!built.geometry.implant) {
                continue;
            }
            CHECK(test::deepestInside(*bone.surface, built.geometry.implant->shell) <= 0.05f);
            // A span over the crack: the path leaves the bone on one side of the
            // crack's mouth and meets it again on the other, within 1.5 mm of the edges.
            const Fit& fit = *built.geometry.fit;
            const bool spanned = std::any_of(fit.spans.begin(), fit.spans.end(), [&](const Span& span) {
                const float from = bonePathPoint(built.geometry.baseline, span.fromS).z,
                            to = bonePathPoint(built.geometry.baseline, span.toS).z;
                const float reach = 0.5f * crack.width + 1.5f;
                return from * to < 0.0f && std::abs(from) <= reach && std::abs(to) <= reach;
            });
            CHECK_MESSAGE(spanned, fit.spans.size() << " spans under the plate, none across the crack");
            // The crack is no bone under the plate, its floor 5 mm down no gap:
            // beside it the plate lies on the sphere, so the largest gap is small.
            CHECK(fit.maxGapMm < 0.5f);
            // A hole over the crack has no bone to hold its screw; one beside it does.
            for (std::size_t h = 0; h < fit.rings.size(); ++h) {
                const glm::vec3 hole = built.geometry.implant->rings[h].centre;
                CAPTURE(hole);
                if (std::abs(hole.z) < 0.5f * crack.width) {
                    CHECK_FALSE(fit.rings[h].onBone);
                } else if (std::abs(hole.z) > 0.5f * (crack.width + plate.ringOuterDiameter)) {
                    CHECK(fit.rings[h].onBone);
                }
            }
        }
    }
}

TEST_CASE("corner: a plate across an 80 or 110 deg concave corner does not fold, and stands off it by the "
          "gap its bars' stiffness leaves, which the verdict names")
{
    for (const float angle : {80.0f, 110.0f}) {
        const test::PropertyBone bone = hardBone("corner_" + std::to_string(int(angle)));
        const float theta = glm::radians(angle);
        const float turn = std::numbers::pi_v<float> - theta; // from the floor's direction to the wall's
        for (const PlateSpec& plate : test::builtinCatalog().plates()) {
            if (!plate.straight()) {
                continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
            }
            CAPTURE(angle);
            // Even bent to the system's radius everywhere, a plate from the floor
            // to the wall passes the corner no closer than the circle of that
            // radius touching both faces: r (1 - sin(theta / 2)) from them.
            const float r = plate.system.minBendRadius;
            const float rolling = r * (1.0f - std::sin(0.5f * theta));
            // Only the bars bend, each at most its length over r: a plate that
            // cannot turn the corner's whole angle ends tilted by at least half of
            // what is missing at one end, whose ring then stands off its face by D sin(that).
            float bendable = 0.0f;
            for (const float pitch : plate.pitches) {
                bendable += std::max(0.0f, pitch - plate.ringOuterDiameter) / r;
            }
            const float tilted = plate.ringOuterDiameter * std::sin(0.5f * std::max(0.0f, turn - bendable));
            // Marching cubes fills the sharp corner by a fraction of its 0.4 mm voxel.
            const float lowest = std::max(rolling, tilted) - 0.3f;
            // On the floor 1 mm before the corner, aimed at the wall.
            const Built built = build(bone, plate.id, {-1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
            CAPTURE(built.command);
            checkPhysical(plate, built.geometry);
            if (!built.geometry.fit) {
                continue;
            }
            const Fit& fit = *built.geometry.fit;
            MESSAGE(plate.id << " across the " << angle << " deg corner: largest gap " << fit.maxGapMm
                             << " mm (at least " << lowest << "), " << std::string(verdictName(fit.verdict)));
            // A plate in the bone would show a smaller gap: the bound holds only for one outside it.
            CHECK(test::deepestInside(*bone.surface, built.geometry.implant->shell) <= 0.05f);
            CHECK(fit.maxGapMm > 0.0f);
            CHECK(fit.maxGapMm >= lowest);
            if (fit.maxGapMm > test::builtinCatalog().fit().fitsMaxGap) {
                CHECK(fit.verdict != Verdict::Fits);
                CHECK(std::any_of(fit.reasons.begin(), fit.reasons.end(), [](const std::string& reason) {
                    return reason.find("gap") != std::string::npos;
                }));
            }
        }
    }
}
