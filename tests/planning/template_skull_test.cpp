// Bending templates on the real skull (when the shared data is there): two
// plates far apart on the forehead give two closed shells, two plates 5 mm
// apart give one; each is printable and the bone under every ring; with pilot
// holes, each runs along its screw's axis.
#include <doctest/doctest.h>

#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"
#include "planning/template/base_direction.h"
#include "planning/template_checks.h"

using namespace platefit;

namespace {

// An M-4138 across the forehead (the face looks toward -y) at height z, x
// mm to the patient's left, its axis along x.
PlannedPlate foreheadPlate(const Surface& bone, float x, float z)
{
    const auto hit = bone.pick({{x, -300.0f, z}, {0.0f, 1.0f, 0.0f}});
    REQUIRE(hit);
    return {"M-4138", hit->point, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, true};
}

// The templates with and without pilot holes: printable, the bone under
// every ring, and the holes along the screw axes.
void checkTemplates(const Surface& bone, const std::vector<PlannedPlate>& planned, std::size_t expected)
{
    const auto built = test::buildPlatesFor(bone, planned);
    for (const bool holes : {false, true}) {
        CAPTURE(holes);
        const auto templates = test::templatesOf(bone, planned, built, {6.0f, 3.0f, holes});
        REQUIRE(templates.size() == expected);
        for (const BendingTemplate& made : templates) {
            test::checkPrintable(made.solid.mesh);
            MESSAGE("template of " << made.plates.size() << " plates"
                                   << std::string(holes ? " with pilot holes: " : ": ")
                                   << made.solid.mesh.triangles.size() << " triangles");
            if (holes) {
                test::checkPilotHoles(made, built);
                continue;
            }
            for (std::size_t number : made.plates) {
                test::checkRingsStandOffByTheirGap(made.solid.mesh, built[number - 1]);
            }
        }
    }
}

} // namespace

TEST_CASE("two plates far apart on the skull get a template each; two 5 mm apart share one")
{
    const auto bone = test::templateSkull();
    if (!bone) {
        return;
    }
    SUBCASE("far apart")
    {
        checkTemplates(*bone, {foreheadPlate(*bone, -35.0f, 60.0f), foreheadPlate(*bone, 35.0f, 60.0f)}, 2);
    }
    SUBCASE("5 mm apart: rings of 5 mm, their centres 10 mm apart")
    {
        checkTemplates(*bone, {foreheadPlate(*bone, 0.0f, 55.0f), foreheadPlate(*bone, 0.0f, 65.0f)}, 1);
    }
}

TEST_CASE("pilot holes of an M-4138 on the forehead at x = 35 mm, z = 60 mm (once refused)")
{
    const auto bone = test::templateSkull();
    if (!bone) {
        return;
    }
    // Its base with the holes is split into triangles: the holes' corners,
    // carried down their axes one by one, once doubled back on the base.
    {
        const std::vector<PlannedPlate> planned{foreheadPlate(*bone, 35.0f, 60.0f)};
        const auto built = test::buildPlatesFor(*bone, planned);
        const auto templates = test::templatesOf(*bone, planned, built, {6.0f, 3.0f, true});
        REQUIRE(templates.size() == 1);
        test::checkPrintable(templates[0].solid.mesh);
        test::checkPilotHoles(templates[0], built);
    }
}

TEST_CASE("four M-4320 on the side of the face (the plan the issue was refused on): three make templates")
{
    const auto bone = test::templateSkull();
    if (!bone) {
        return;
    }
    const float d = 0.70710678f;
    std::vector<PlannedPlate> planned;
    for (const auto& [centre, direction] :
         {std::pair{glm::vec3(-27.8353f, -27.8353f, -27.8353f), glm::vec3(d, -d, 0.0f)},
          std::pair{glm::vec3(-55.4125f, -55.4125f, 0.0f), glm::vec3(d, -d, 0.0f)},
          std::pair{glm::vec3(-50.2409f, -50.2409f, 50.2409f), glm::vec3(d, -d, 0.0f)},
          std::pair{glm::vec3(-31.2715f, 0.0f, -31.2714f), glm::vec3(0.0f, -1.0f, 0.0f)}}) {
        planned.push_back({"M-4320", centre, direction, {}, BaselineMethod::Walk, 1.0f, true});
    }
    std::vector<PlateGeometry> built;
    std::vector<TemplatePlate> plates;
    for (const PlannedPlate& plate : planned) {
        built.push_back(computePlate(*bone, test::builtinCatalog(), plate, PlateRequest{true}));
        REQUIRE(built.back().implant);
    }
    for (std::size_t i = 0; i < built.size(); ++i) {
        plates.push_back({i + 1, test::builtinCatalog().find("M-4320"), &*built[i].implant});
    }
    // Plate 2 wraps round the cheek: the bone between its rings turns more
    // than any flat base keeps whole; it is refused, named.
    const auto all = buildTemplates(*bone, plates, {});
    REQUIRE_FALSE(all.ok());
    CHECK(all.error().find("the template of plate 2: the bone between its rings turns more than 75") == 0);
    // Plates 1 and 4 share a template (once refused: the bone turns too far
    // from the mean plane's normal); plate 3 has its own.
    plates.erase(plates.begin() + 1);
    const auto templates = buildTemplates(*bone, plates, {});
    REQUIRE_MESSAGE(templates.ok(), templates.error());
    REQUIRE(templates->size() == 2);
    CHECK((*templates)[0].plates == std::vector<std::size_t>{1, 4});
    for (const BendingTemplate& made : *templates) {
        test::checkPrintable(made.solid.mesh);
        test::checkEdgesPaired(made.solid.mesh);
        CHECK(made.steepestDeg <= kTopSteepestDeg + 0.01f);
        MESSAGE("template of " << made.plates.size() << " plates: " << made.areaTrimmedMm2
                               << " mm^2 trimmed, the top within " << made.steepestDeg
                               << " degrees of the base's normal");
    }
}
