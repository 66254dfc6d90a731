// The viewer's CT volume surfaces: a step-2 preview, then the full mesh, then
// the bone over that mesh, all from the worker; only the latest request's come
// out, and a cancelled one stops; a bone whose threshold changes keeps its
// plates, moved onto the new surface.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "app/model/app_state.h"
#include "app/model/volume_surfaces.h"
#include "app_fixtures.h"
#include "mesh/mesh_topology.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using test::boneVolume;
using test::builtinCatalog;

// A ball of bone: the value is 30 - distance from the origin (mm), so the
// surface at threshold t is the sphere of radius 30 - t.
constexpr float ballRadius = 30.0f;

BoneVolume ballVolume()
{
    return boneVolume(test::sampleVolume({81, 81, 81}, glm::vec3(1.0f), glm::vec3(-40.0f), glm::mat3(1.0f),
                                         test::ballField({}, ballRadius)));
}

// The largest distance of a vertex from the sphere of this radius about the origin.
float worstRadiusError(const TriMesh& mesh, float radius)
{
    float worst = 0.0f;
    for (const glm::vec3& p : mesh.positions) {
        worst = std::max(worst, std::abs(glm::length(p) - radius));
    }
    return worst;
}

SurfaceSource ballSource()
{
    SurfaceSource source;
    source.path = "ball.nrrd";
    return source;
}

using Stage = VolumeSurfaces::Stage;

// The update of a stage, or nullptr.
const VolumeSurfaces::Update* stageOf(const std::vector<VolumeSurfaces::Update>& updates, Stage stage)
{
    for (const auto& update : updates) {
        if (update.stage == stage) {
            return &update;
        }
    }
    return nullptr;
}

float degreesBetween(glm::vec3 a, glm::vec3 b)
{
    float cosine = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(cosine, -1.0f, 1.0f)));
}

} // namespace

TEST_CASE("a threshold request gives a step-2 preview, then the full mesh, then the bone over it")
{
    VolumeSurfaces surfaces;
    surfaces.request(ballVolume(), ballSource(), 5.0f);
    REQUIRE(surfaces.pendingIso().has_value());
    CHECK(*surfaces.pendingIso() == 5.0f);
    surfaces.waitIdle();
    auto updates = surfaces.poll();
    REQUIRE(updates.size() == 3);
    CHECK(updates[0].stage == Stage::Preview);
    CHECK(updates[1].stage == Stage::FullMesh);
    CHECK(updates[2].stage == Stage::Full);
    for (const auto& update : updates) {
        REQUIRE(update.status.ok());
        REQUIRE(update.mesh != nullptr);
    }
    CHECK_FALSE(surfaces.pendingIso().has_value());

    const TriMesh& preview = *updates[0].mesh;
    const TriMesh& full = *updates[1].mesh;
    CHECK(preview.triangles.size() * 3 < full.triangles.size()); // about a quarter
    CHECK(worstRadiusError(full, ballRadius - 5.0f) < 0.5f);     // half a voxel
    CHECK(worstRadiusError(preview, ballRadius - 5.0f) < 1.0f);  // half a preview voxel
    REQUIRE(updates[2].bone.has_value());
    const Bone& bone = *updates[2].bone;
    CHECK(bone.surface->sharedMesh() == updates[1].mesh); // the mesh shown is the one planned on
    CHECK(bone.source.iso == 5.0f);
    CHECK(bone.source.path == "ball.nrrd");
    CHECK(bone.volume.has_value()); // kept for the next change of threshold
}

TEST_CASE("the full mesh follows the preview by itself; its BVH starts once the full mesh is shown")
{
    VolumeSurfaces surfaces;
    surfaces.request(ballVolume(), ballSource(), 5.0f);
    // waitIdle would start the BVH itself: the worker is waited for by
    // polling, as the window does, until the stages it runs are done.
    const auto next = [&surfaces] {
        std::vector<VolumeSurfaces::Update> updates;
        while (updates.empty()) {
            updates = surfaces.poll();
        }
        return updates;
    };
    std::vector<Stage> seen;
    auto updates = next();
    for (const auto& update : updates) {
        seen.push_back(update.stage);
    }
    if (seen.size() == 1) { // the preview alone: the full mesh comes without shown()
        CHECK_FALSE(surfaces.shown());
        updates = next();
        REQUIRE(updates.size() == 1);
        seen.push_back(updates[0].stage);
    }
    REQUIRE(seen == std::vector<Stage>{Stage::Preview, Stage::FullMesh});
    // The ball's BVH takes milliseconds: had it started by itself, it would be
    // out after this pause. It waits for the full mesh to be on screen.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    CHECK(surfaces.poll().empty());
    CHECK(surfaces.shown());
    updates = next();
    REQUIRE(updates.size() == 1);
    CHECK(updates[0].stage == Stage::Full);
    CHECK_FALSE(surfaces.shown());
    CHECK_FALSE(surfaces.busy());
}

TEST_CASE("only the latest threshold's surfaces come out; a cancelled request gives none")
{
    auto volume = ballVolume();
    VolumeSurfaces surfaces;
    for (float iso : {2.0f, 4.0f, 6.0f, 8.0f}) { // a slider dragged faster than the worker builds
        surfaces.request(volume, ballSource(), iso);
    }
    surfaces.waitIdle();
    auto updates = surfaces.poll();
    REQUIRE(updates.size() == 3);
    for (const auto& update : updates) {
        REQUIRE(update.status.ok());
        CHECK(worstRadiusError(*update.mesh, ballRadius - 8.0f) < 1.0f);
    }
    REQUIRE(updates.back().bone.has_value());
    CHECK(updates.back().bone->source.iso == 8.0f);

    surfaces.request(volume, ballSource(), 3.0f);
    surfaces.cancel();
    CHECK_FALSE(surfaces.pendingIso().has_value());
    CHECK_FALSE(surfaces.progress().has_value());
    surfaces.waitIdle();
    CHECK(surfaces.poll().empty());
}

TEST_CASE("a cancelled request gives nothing, and the surface before it stays")
{
    VolumeSurfaces surfaces;
    surfaces.request(ballVolume(), ballSource(), 5.0f);
    surfaces.waitIdle();
    auto before = surfaces.poll();
    REQUIRE(before.size() == 3);
    const std::shared_ptr<const TriMesh> kept = before.back().mesh;

    surfaces.request(ballVolume(), ballSource(), 8.0f);
    surfaces.poll();
    surfaces.cancel(); // whatever stage runs stops (the isosurface's own test shows it stops early)
    surfaces.waitIdle();
    CHECK(surfaces.poll().empty());
    CHECK_FALSE(surfaces.shown()); // and no later stage starts
    CHECK(worstRadiusError(*kept, ballRadius - 5.0f) < 0.5f);
}

TEST_CASE("a threshold with no surface is an error naming the file and the values")
{
    VolumeSurfaces surfaces;
    surfaces.request(ballVolume(), ballSource(), 100.0f);
    surfaces.waitIdle();
    auto updates = surfaces.poll();
    REQUIRE(updates.size() == 2);
    for (const auto& update : updates) {
        REQUIRE_FALSE(update.status.ok());
        CHECK(update.status.error().find("ball.nrrd") != std::string::npos);
        CHECK(update.status.error().find("no surface at threshold 100") != std::string::npos);
    }
}

TEST_CASE("a new threshold keeps every plate and moves it onto the new surface")
{
    auto volume = ballVolume();
    auto thick = boneFromVolume(volume, {"ball.nrrd", 1.0f, 5.0f, 1, false});
    REQUIRE(thick.ok());
    AppState state(builtinCatalog());
    state.openBone(std::move(*thick));

    REQUIRE(state.placeAt({0.0f, -27.0f, 0.0f}).ok()); // snapped onto the sphere of radius 25
    state.setAngle(30.0f);
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({5.0f, 0.0f, 26.0f}).ok());
    const auto& samples = state.current().geometry.baseline.samples;
    REQUIRE(samples.size() > 4);
    state.moveMarker(samples[1].s,
                     samples[1].p + glm::vec3(0.5f, 0.0f, 0.0f)); // an edit, off the surface a little
    const PlannedPlate keptBefore = state.kept()[0].planned;
    const PlannedPlate currentBefore = state.current().planned;
    const std::uint64_t revision = state.current().revision;

    auto thin = boneFromVolume(volume, {"ball.nrrd", 1.0f, 10.0f, 1, false}); // radius 20
    REQUIRE(thin.ok());
    state.replaceBone(std::move(*thin));

    REQUIRE(state.kept().size() == 1);
    REQUIRE(state.current().placed);
    CHECK(state.current().revision > revision); // its shell is built again
    for (const PlateSlot* slot : state.placedPlates()) {
        const PlannedPlate& before = slot == &state.kept()[0] ? keptBefore : currentBefore;
        const PlannedPlate& after = slot->planned;
        CHECK(glm::length(after.centre) == doctest::Approx(20.0f).epsilon(0.02));
        CHECK(degreesBetween(after.centre, before.centre) < 1.0f); // straight in, along the radius
        CHECK(degreesBetween(after.direction, before.direction) < 1.0f);
        REQUIRE(slot->geometry.problem.empty());
        for (const BaselineSample& sample : slot->geometry.baseline.samples) {
            CHECK(std::abs(glm::length(sample.p) - 20.0f) < 0.5f);
        }
        for (const EditedMarker& marker : after.markers) {
            CHECK(std::abs(glm::length(marker.position) - 20.0f) < 0.5f);
        }
    }
    CHECK(state.current().planned.markers.size() == 1);
    Plan plan = state.toPlan();
    CHECK(plan.meshIso == 10.0f); // a saved plan reopens at the new threshold
    CHECK(plan.plates.size() == 2);
}

TEST_CASE("a plan's volume is rebuilt at the plan's step and pieces, and saved so again")
{
    const auto folder = test::scratchDir("volume_plan_source");
    const glm::vec3 centre(30.0f);
    const auto volumePath = folder / "shell.inr";
    test::writeFloatInr(volumePath,
                        test::sampleVolume({61, 61, 61}, glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                                           test::shellField(centre, 14.0f, 24.0f)));
    Plan plan;
    plan.meshPath = volumePath;
    plan.meshIso = 0.0f;
    plan.meshStep = 2;
    plan.meshAllPieces = true;
    // On the cavity's wall, which only every piece has.
    plan.plates.push_back(
        {"M-4138", centre + glm::vec3(0.0f, 0.0f, 14.0f), {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, false});
    REQUIRE(savePlan(plan, folder / "plan.json").ok());

    AppState state(builtinCatalog());
    std::string warning;
    REQUIRE(state.openPlan(folder / "plan.json", std::nullopt, &warning).ok());
    CHECK(warning.empty());
    CHECK(state.bone().source.step == 2);
    CHECK(state.bone().source.allPieces);
    const TriMesh& mesh = state.bone().surface->mesh();
    CHECK(checkShell(mesh).components == 2);
    auto full = boneFromVolume(*state.bone().volume, {volumePath, 1.0f, 0.0f, 1, true});
    REQUIRE(full.ok());
    CHECK(mesh.triangles.size() * 3 < full->surface->mesh().triangles.size()); // every second voxel
    REQUIRE(state.current().placed);
    CHECK(state.current().geometry.problem.empty());
    CHECK(glm::distance(state.current().geometry.placement.centre, centre) ==
          doctest::Approx(14.0f).epsilon(0.05));
    const Plan again = state.toPlan();
    CHECK(again.meshStep == 2);
    CHECK(again.meshAllPieces);

    // The viewer's own bone of a volume: full resolution, the largest piece.
    REQUIRE(state.openBone(volumePath, 0.0f).ok());
    CHECK(checkShell(state.bone().surface->mesh()).components == 1);
    CHECK(state.toPlan().meshStep == 1);
    CHECK_FALSE(state.toPlan().meshAllPieces);
}

TEST_CASE("a new threshold keeps the bone's step and pieces")
{
    const glm::vec3 centre(30.0f);
    const BoneVolume shell =
        boneVolume(test::sampleVolume({61, 61, 61}, glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                                      test::shellField(centre, 14.0f, 24.0f)));
    VolumeSurfaces surfaces;
    surfaces.request(shell, SurfaceSource{"shell.inr", 1.0f, 0.0f, 2, true}, 1.0f);
    surfaces.waitIdle();
    auto updates = surfaces.poll();
    REQUIRE(updates.size() == 3);
    const VolumeSurfaces::Update* full = stageOf(updates, Stage::Full);
    REQUIRE(full != nullptr);
    REQUIRE(full->bone.has_value());
    const Bone& bone = *full->bone;
    CHECK(bone.source.step == 2);
    CHECK(bone.source.allPieces);
    CHECK(bone.source.iso == 1.0f);
    CHECK(checkShell(bone.surface->mesh()).components == 2); // both walls, as the plan had them
    const VolumeSurfaces::Update* preview = stageOf(updates, Stage::Preview);
    REQUIRE(preview != nullptr);
    REQUIRE(preview->mesh != nullptr);
    // The preview: every second voxel of those, about a quarter of the triangles.
    CHECK(preview->mesh->triangles.size() * 3 < bone.mesh().triangles.size());
    CHECK(checkShell(*preview->mesh).components == 2);
}

} // namespace platefit
