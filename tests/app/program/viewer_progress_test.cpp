// The status line's progress under a virtual display, driven by real X events
// (xdotool): the Cancel beside the bar of a CT surface being built, clicked
// while the Bone threshold slider's new surface is built, leaves the plan's
// bone, threshold and plate as they were (a click beside it does not: the
// surface comes). Skips when xdotool or Xvfb is missing.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include "planning/plan/plan.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"
#include "viewer_drive.h"

namespace platefit {

TEST_CASE("the status line's Cancel stops the Bone threshold slider's surface: the plan stays as it was")
{
    if (!test::canDriveX()) {
        return;
    }
    const auto folder = test::scratchDir("viewer_cancel_surface");
    // A ball of bone (the value 18 - the distance from the centre) inside a
    // foam (a gyroid of 32 mm cells about -90 beyond 40 mm of it): at threshold 0
    // the ball alone, opened at once; at -90 the ball and the foam, some
    // 2 million triangles, whose surface takes seconds to build.
    const glm::vec3 centre(100.0f);
    const auto field = [centre](glm::vec3 p) {
        const float d = glm::distance(p, centre);
        if (d < 40.0f) {
            return 18.0f - d;
        }
        const glm::vec3 q = p * (glm::two_pi<float>() / 32.0f);
        return -90.0f + 10.0f * (std::sin(q.x) * std::cos(q.y) + std::sin(q.y) * std::cos(q.z) +
                                 std::sin(q.z) * std::cos(q.x));
    };
    const auto volume = folder / "ball.inr";
    test::writeFloatInr(volume,
                        test::sampleVolume({200, 200, 200}, glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f), field));
    Plan plan;
    plan.meshPath = volume;
    plan.meshIso = 0.0f;
    PlannedPlate top;
    top.id = "M-4138";
    top.centre = centre + glm::vec3(0.0f, 0.0f, 18.0f);
    top.direction = {1.0f, 0.0f, 0.0f};
    top.kept = true;
    plan.plates = {top};
    const auto planPath = folder / "plan.json";

    // At 1000x700 with one kept plate: the panel's Bone threshold slider (as in
    // the threshold test), and the status line's Cancel while the surface at
    // -90 is built (re-measure them on building.xwd when the panel or the status line change).
    const glm::ivec2 slider(105, 526), cancel(645, 686);
    const auto driveClicking = [&](glm::ivec2 click) {
        REQUIRE(savePlan(plan, planPath).ok());
        REQUIRE(test::drive("drive_cancel_surface.sh",
                            test::quoted(planPath) + " 1000x700 " + std::to_string(slider.x) + " " +
                                std::to_string(slider.y) + " -90 " + std::to_string(click.x) + " " +
                                std::to_string(click.y) + " " + test::quoted(folder)) == 0);
    };

    // The same, the click on the status line's bone name: the surface at -90
    // is built within the script's wait, and its plate moved onto it.
    driveClicking({40, cancel.y});
    auto built = loadPlan(planPath);
    REQUIRE(built.ok());
    REQUIRE(built->meshIso.has_value());
    CHECK(*built->meshIso == -90.0f);
    REQUIRE(built->plates.size() == 1);
    CHECK(glm::distance(built->plates[0].centre, top.centre) > 5.0f);

    driveClicking(cancel);
    auto saved = loadPlan(planPath);
    REQUIRE(saved.ok());
    CHECK(saved->meshPath.filename() == "ball.inr");
    REQUIRE(saved->meshIso.has_value());
    CHECK(*saved->meshIso == 0.0f); // not -90: that surface was cancelled
    REQUIRE(saved->plates.size() == 1);
    CHECK(saved->plates[0].kept);
    CHECK(glm::distance(saved->plates[0].centre, top.centre) < 0.5f); // not moved onto the foam
}

} // namespace platefit
