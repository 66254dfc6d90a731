// Bending templates on the real skull (when the shared data is there): two
// plates far apart on the forehead give two closed shells, two plates 5 mm
// apart give one; each is printable and the bone under every ring; with pilot
// holes, each runs along its screw's axis.
#include <doctest/doctest.h>

#include <filesystem>

#include "mesh/mesh_io.h"
#include "planning/baseline_checks.h"
#include "planning/template_checks.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

std::shared_ptr<const Surface> skull()
{
    const auto path = test::sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string() << " is absent");
        return nullptr;
    }
    Expected<LoadedMesh> loaded = loadMesh(path);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error());
    return test::surfaceOf(std::move(loaded->mesh));
}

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
    const auto bone = skull();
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
