// Bending templates at many sites of the real skull (when the shared data is
// there): the bench's points and more, found by rays from outside toward the
// skull's centre, with several plates and directions, alone and two sharing,
// with and without pilot holes. Every template made is one closed,
// outward-oriented shell that does not cross itself (by the mesh room's
// checks and by counting its edges here), and holds the bone under every
// ring; a refusal names the template's plates and why. Refusals are counted,
// and kept from growing.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"
#include "planning/template/plate_footprint.h"
#include "planning/template/template_region.h"
#include "planning/template_checks.h"

using namespace platefit;

namespace {

// The skull's surface points hit by rays toward its bounding box's centre:
// first along the 26 directions of a cube's faces, edges and corners (the
// bench's), then along a spiral of `spiral` directions spread over the sphere.
std::vector<Placement> sites(const Surface& bone, int spiral)
{
    std::vector<glm::vec3> outward;
    for (int x = -1; x <= 1; ++x) {
        for (int y = -1; y <= 1; ++y) {
            for (int z = -1; z <= 1; ++z) {
                if (x != 0 || y != 0 || z != 0) {
                    outward.push_back(glm::normalize(glm::vec3(x, y, z)));
                }
            }
        }
    }
    const float golden = std::numbers::pi_v<float> * (3.0f - std::sqrt(5.0f));
    for (int i = 0; i < spiral; ++i) {
        const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(spiral);
        const float r = std::sqrt(1.0f - z * z);
        outward.push_back({r * std::cos(golden * float(i)), r * std::sin(golden * float(i)), z});
    }
    const Box& bounds = bone.bounds();
    std::vector<Placement> found;
    for (const glm::vec3& out : outward) {
        if (const auto hit = bone.pick({bounds.centre() + bounds.diagonal() * out, -out})) {
            found.push_back({hit->point, hit->normal, directionFromAngle(hit->normal, 0.0f)});
        }
    }
    return found;
}

// A plate at the site, turned by degrees about its normal; empty when it does
// not fit there (the bone ends under it: no template to make).
std::optional<PlateGeometry> plateAt(const Surface& bone, const PlannedPlate& planned)
{
    PlateGeometry built = computePlate(bone, test::builtinCatalog(), planned, PlateRequest{true});
    if (!built.problem.empty() || !built.implant || !built.fit) {
        return std::nullopt;
    }
    return built;
}

// The second plate of a pair: beside the first, `apart` mm across its
// direction, on the bone a ray down the site's normal finds.
std::optional<PlannedPlate> besideOf(const Surface& bone, const Placement& site, const PlannedPlate& first,
                                     float apart)
{
    const glm::vec3 across = glm::normalize(glm::cross(site.normal, first.direction));
    const auto hit =
        bone.pick({site.centre + apart * across + 20.0f * site.normal, -site.normal, 0.0f, 40.0f});
    if (!hit) {
        return std::nullopt;
    }
    PlannedPlate second = first;
    second.centre = hit->point;
    second.direction = glm::normalize(first.direction - glm::dot(first.direction, hit->normal) * hit->normal);
    return second;
}

// A plate that fits stands at most this far off the bone (DESIGN.md).
constexpr float kFittingGapMm = 1.5f;

// Where the bone lies under a ring along its screw axis, within
// kFittingGapMm of it and on the plate's footprint (a ring at the bone's edge
// may have none), the template's top is there too, within 0.05 mm, or raised
// on it by the seat's rim at most: a bone triangle wider than the rim with
// every corner on it is raised whole (a known limit on coarse bone).
void checkTopIsTheBoneUnderRings(const Surface& bone, const TriMesh& shell, const PlateFootprint& footprint,
                                 const Implant& implant)
{
    const auto model = test::surfaceOf(shell);
    for (const ImplantRing& ring : implant.rings) {
        const Ray down{ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 20.0f};
        const auto onBone = bone.pick(down);
        if (!onBone || onBone->distance > 0.5f + kFittingGapMm || footprint.distance(onBone->point) > 0.0f) {
            continue;
        }
        const auto onTop = model->pick(down);
        CHECK(onTop);
        const float raised = onBone->distance - (onTop ? onTop->distance : 0.0f);
        CHECK(raised >= -0.05f);
        CHECK(raised <= kSeatRimHeightMm + 0.05f);
    }
}

struct Tally {
    std::size_t tried = 0; // plans whose plates were built
    std::size_t made = 0;  // templates
    std::size_t refused = 0;
    std::size_t apart = 0; // templates of a plate made apart from the plates its region touches
    std::size_t unlabelledCrossing = 0, unlabelledNoStretch = 0;
    std::size_t holes = 0;                 // pilot holes made
    std::array<std::size_t, 5> blind{};    // of them, blind, by why (BlindReason)
    std::vector<std::string> reasons;

    double refusedShare() const { return double(refused) / double(std::max<std::size_t>(tried, 1)); }
};

void makeAndCheck(const Surface& bone, const std::vector<PlannedPlate>& planned, bool holes, Tally& tally,
                  std::size_t site)
{
    std::vector<PlateGeometry> built;
    std::vector<TemplatePlate> plates;
    for (const PlannedPlate& one : planned) {
        auto geometry = plateAt(bone, one);
        if (!geometry) {
            return;
        }
        built.push_back(std::move(*geometry));
    }
    for (std::size_t i = 0; i < built.size(); ++i) {
        plates.push_back({i + 1, test::builtinCatalog().find(planned[i].id), &*built[i].implant});
    }
    ++tally.tried;
    const auto templates = buildTemplates(bone, plates, {6.0f, 3.0f, holes});
    if (!templates) {
        ++tally.refused;
        CHECK(templates.error().find("plate") != std::string::npos);
        tally.reasons.push_back("site " + std::to_string(site) + ": " + templates.error());
        return;
    }
    for (const BendingTemplate& made : *templates) {
        ++tally.made;
        if (!made.apartFrom.empty()) {
            ++tally.apart;
            MESSAGE("site " << site << ": plate " << made.plates[0] << " made apart");
        }
        CHECK(made.plates.size() + made.apartFrom.size() <= planned.size());
        if (!made.solid.label) {
            ++(made.labelCrossedSolid ? tally.unlabelledCrossing : tally.unlabelledNoStretch);
        }
        test::checkPrintable(made.solid.mesh);
        test::checkEdgesPaired(made.solid.mesh);
        if (holes) {
            test::checkPilotHoles(made, built);
            for (const PilotHoleWall& wall : made.solid.pilotHoles) {
                ++tally.holes;
                if (wall.blind != BlindReason::None) {
                    ++tally.blind[std::size_t(wall.blind)];
                }
            }
        } else {
            for (std::size_t number : made.plates) {
                const Implant& implant = *built[number - 1].implant;
                checkTopIsTheBoneUnderRings(
                    bone, made.solid.mesh,
                    plateFootprint(*test::builtinCatalog().find(planned[number - 1].id), implant), implant);
            }
        }
    }
}

} // namespace

TEST_CASE("templates at many sites of the skull are printable shells, or refused with the reason, rarely")
{
    const auto bone = test::templateSkull();
    if (!bone) {
        return;
    }
    const std::vector<Placement> at = sites(*bone, 30);
    CHECK(at.size() >= 50);
    struct Kind {
        const char* id;
        float degrees;
    };
    const Kind kinds[] = {{"M-4138", 0.0f}, {"M-4320", 90.0f}, {"M-4322", 45.0f}};
    Tally plain, drilled; // without and with pilot holes
    for (std::size_t s = 0; s < at.size(); ++s) {
        const Kind& kind = kinds[s % std::size(kinds)];
        CAPTURE(s);
        CAPTURE(std::string(kind.id));
        const PlannedPlate first{
            kind.id, at[s].centre, directionFromAngle(at[s].normal, kind.degrees), {}, BaselineMethod::Walk,
            1.0f,    true};
        for (const bool holes : {false, true}) {
            CAPTURE(holes);
            Tally& tally = holes ? drilled : plain;
            makeAndCheck(*bone, {first}, holes, tally, s);
            if (const auto second = besideOf(*bone, at[s], first, 12.0f)) {
                makeAndCheck(*bone, {first, *second}, holes, tally, s);
            }
        }
    }
    for (const Tally* tally : {&plain, &drilled}) {
        MESSAGE(std::string(tally == &plain ? "without" : "with")
                << " pilot holes: " << tally->tried << " plans, " << tally->made << " templates made ("
                << tally->apart << " apart from a plate whose region touches), " << tally->refused
                << " refused; unlabelled: " << tally->unlabelledCrossing << " for crossing the solid, "
                << tally->unlabelledNoStretch << " for want of a stretch");
        if (tally == &drilled) {
            MESSAGE(tally->holes << " pilot holes, blind: " << tally->blind[std::size_t(BlindReason::Steep)] << " steep, "
                                 << tally->blind[std::size_t(BlindReason::LeavesSide)] << " leaving through the side, "
                                 << tally->blind[std::size_t(BlindReason::MeetsHole)] << " meeting another hole, "
                                 << tally->blind[std::size_t(BlindReason::CrossesTemplate)]
                                 << " running into the template through");
        }
        for (const std::string& reason : tally->reasons) {
            MESSAGE("refused: " << reason);
        }
        CHECK(tally->tried >= 100);
    }
    // Measured on skull_yahoo.stl: 9 of 109 plans refused without pilot
    // holes (bone that folds under the rings); with them 21 of 109 (53 before
    // holes that cannot run through were made blind: 16 leaving through the
    // side, 14 meeting the top's edge, 15 walls crossing the template, 5 too
    // steep), of 594 holes made 18 blind for their steepness, 57 for leaving
    // through the side, 12 for meeting another hole before the base. Left:
    // the bone's own folds (as without holes), a ring over the bone's edge,
    // two of a plate's holes that meet, 3 holes with no room for 1.5 mm.
    // Before the base's direction was chosen, 71 of the 218 in all. The pair
    // at site 38, once refused (the bone between its plates would fall in
    // pieces on one base), is made plate by plate.
    CHECK(plain.apart >= 2);
    CHECK(plain.refusedShare() <= 0.09);
    CHECK(drilled.refusedShare() <= 0.2);
    CHECK(drilled.holes >= 550);
}

TEST_CASE("two M-4322 at site 38, whose bone falls in pieces on one base, get a template each (once refused)")
{
    const auto bone = test::templateSkull();
    if (!bone) {
        return;
    }
    const std::vector<Placement> at = sites(*bone, 30);
    REQUIRE(at.size() > 38);
    const glm::vec3 direction = directionFromAngle(at[38].normal, 45.0f);
    const PlannedPlate first{"M-4322", at[38].centre, direction, {}, BaselineMethod::Walk, 1.0f, true};
    const auto second = besideOf(*bone, at[38], first, 12.0f);
    REQUIRE(second);
    const std::vector<PlannedPlate> planned{first, *second};
    // As the sites above, the plates as built (the bone there dents into
    // them by up to 1.5 mm: the plates' own tests' limit is not this one's).
    std::vector<PlateGeometry> built;
    std::vector<TemplatePlate> plates;
    for (const PlannedPlate& plate : planned) {
        auto geometry = plateAt(*bone, plate);
        REQUIRE(geometry);
        built.push_back(std::move(*geometry));
    }
    // Their regions share bone: they would share one template.
    std::vector<std::vector<std::uint32_t>> regions;
    for (std::size_t i = 0; i < built.size(); ++i) {
        plates.push_back({i + 1, test::builtinCatalog().find("M-4322"), &*built[i].implant});
        regions.push_back(plateRegion(*bone, plateFootprint(*plates.back().plate, *built[i].implant), 6.0f));
    }
    REQUIRE(groupTouchingRegions(bone->mesh(), regions).size() == 1);
    const auto made = buildTemplates(*bone, plates, {});
    REQUIRE_MESSAGE(made.ok(), made.error());
    const std::vector<BendingTemplate>& templates = *made;
    REQUIRE(templates.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        CAPTURE(i);
        const BendingTemplate& one = templates[i];
        CHECK(one.plates == std::vector<std::size_t>{i + 1});
        CHECK(one.apartFrom == std::vector<std::size_t>{2 - i});
        test::checkPrintable(one.solid.mesh);
        test::checkEdgesPaired(one.solid.mesh);
        const Implant& implant = *built[i].implant;
        checkTopIsTheBoneUnderRings(*bone, one.solid.mesh,
                                    plateFootprint(*test::builtinCatalog().find("M-4322"), implant), implant);
        if (one.solid.label) {
            CHECK(one.solid.label->text == std::to_string(i + 1));
        }
    }
}
