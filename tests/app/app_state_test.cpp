// The viewer's state without a window: placing, turning, dragging markers,
// keeping plates, stale worker results, plans and exports, and bad files that
// must leave the work untouched.
#include <doctest/doctest.h>

#include <cmath>

#include "app/model/app_state.h"
#include "app_fixtures.h"
#include "mesh/mesh_io.h"
#include "planning/bone/detail/bone_hash.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using test::buildAll;
using test::builtinCatalog;
using test::writePlane;

float angleDifference(float a, float b)
{
    float d = std::fmod(a - b + 540.0f, 360.0f) - 180.0f;
    return std::abs(d);
}

} // namespace

TEST_CASE("a click places the current plate on the bone and traces its baseline")
{
    auto folder = test::scratchDir("app_state_place");
    AppState state(builtinCatalog());
    CHECK_FALSE(state.placeAt({0, 0, 0}).ok()); // nothing to place on yet
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({3.0f, -2.0f, 4.0f}).ok()); // above the plane: snapped down
    const PlateSlot& current = state.current();
    CHECK(current.placed);
    CHECK(current.geometry.placement.centre.z == doctest::Approx(0.0f).epsilon(1e-4));
    CHECK(current.geometry.placement.centre.x == doctest::Approx(3.0f).epsilon(1e-3));
    const PlateSpec* spec = state.catalog().find(current.planned.id);
    REQUIRE(spec != nullptr);
    const auto& samples = current.geometry.baseline.samples;
    REQUIRE(samples.size() >= 2);
    // The baseline spans the plate's length on the flat bone.
    CHECK(samples.back().s - samples.front().s >= spec->overallLength() - 1e-3f);
    for (const BaselineSample& sample : samples) {
        CHECK(std::abs(sample.p.z) < 1e-3f);
    }
}

TEST_CASE("moving the centre keeps the plate's direction; the wheel turns it by the step")
{
    auto folder = test::scratchDir("app_state_turn");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0, 0, 0}).ok());
    state.setAngle(30.0f);
    CHECK(angleDifference(state.angle(), 30.0f) < 1e-3f);
    std::uint64_t before = state.current().revision;
    REQUIRE(state.placeAt({10, 5, 0}).ok());
    CHECK(state.current().revision > before);
    CHECK(angleDifference(state.angle(), 30.0f) < 1e-3f);
    state.turn(5.0f);
    CHECK(angleDifference(state.angle(), 35.0f) < 1e-3f);
    // The baseline follows the new aim at once.
    const auto& samples = state.current().geometry.baseline.samples;
    glm::vec3 along = glm::normalize(samples.back().p - samples.front().p);
    CHECK(std::abs(glm::dot(along, state.current().planned.direction)) > 0.999f);
}

TEST_CASE("a dragged marker bends the baseline; Reset markers undoes it")
{
    auto folder = test::scratchDir("app_state_markers");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0, 0, 0}).ok());
    state.setAngle(0.0f);
    glm::vec3 dir = state.current().planned.direction;
    glm::vec3 side = glm::cross(glm::vec3(0, 0, 1), dir);
    glm::vec3 target = 10.0f * dir + 3.0f * side;
    state.moveMarker(10.0f, target);
    REQUIRE(state.current().planned.markers.size() == 1);
    state.moveMarker(10.0f, target); // the same marker again: still one edit
    CHECK(state.current().planned.markers.size() == 1);
    float nearest = 1e9f;
    for (const BaselineSample& sample : state.current().geometry.baseline.samples) {
        nearest = std::min(nearest, glm::length(sample.p - target));
    }
    CHECK(nearest < 0.5f);
    // The marker's sample carries the traced arc length (longer than 10 on the
    // detour), yet it maps back to the edit's key, so a second drag moves the same edit.
    REQUIRE(state.editedSamples().size() == 1);
    const std::size_t sample = state.editedSamples().front();
    const BaselineSample& onMarker = state.current().geometry.baseline.samples[sample];
    CHECK(glm::length(onMarker.p - target) < 1e-2f);
    CHECK(onMarker.s > 10.0f + 0.1f);
    CHECK(state.markerKey(sample) == doctest::Approx(10.0f));
    CHECK(state.markerKey(0) == doctest::Approx(state.current().geometry.baseline.samples[0].s));
    state.resetMarkers();
    CHECK(state.current().planned.markers.empty());
    for (const BaselineSample& sample : state.current().geometry.baseline.samples) {
        CHECK(std::abs(glm::dot(sample.p, side)) < 1e-3f); // straight again
    }
}

TEST_CASE("a plate the worker found not physical is kept as a problem, with no shell to draw")
{
    auto folder = test::scratchDir("app_state_defect");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0, 0, 0}).ok());
    auto jobs = state.takeJobs(true);
    REQUIRE(jobs.size() == 1);
    // What the worker hands back for a plate its builder made unphysical: the
    // pipeline's refusal of a good plate with its third ring moved.
    PlateGeometry result = buildPlateJob(jobs[0].job);
    REQUIRE(result.implant.has_value());
    result.implant->rings[2].centre += 2.0f * result.implant->rings[2].direction;
    REQUIRE_FALSE(keepIfPhysical(*builtinCatalog()->find(jobs[0].job.plate.id), result));
    REQUIRE(state.acceptResult(jobs[0].id, jobs[0].revision, std::move(result)));
    const PlateSlot& current = state.current();
    // The panel shows buildProblem in red for the current plate (and a kept
    // plate without a shell as "(not built)" in red); the scene draws no shell.
    CHECK(current.buildProblem.find(
              " is not a physical plate (a defect of the builder, please report it): rings 2 "
              "and 3 are 8.0 mm apart") != std::string::npos);
    CHECK(current.implant == nullptr);
    CHECK(current.builtRevision == current.revision);
    CHECK_FALSE(state.building(true));
}

TEST_CASE("results for an older revision are dropped")
{
    auto folder = test::scratchDir("app_state_stale");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0, 0, 0}).ok());
    auto jobs = state.takeJobs(true);
    REQUIRE(jobs.size() == 1);
    int id = jobs[0].id;
    std::uint64_t old = jobs[0].revision;
    PlateJob oldJob = jobs[0].job;
    CHECK(state.takeJobs(true).empty()); // already submitted
    state.turn(5.0f);
    CHECK(state.building(true));
    CHECK_FALSE(state.acceptResult(id, old, buildPlateJob(oldJob)));
    CHECK(state.current().implant == nullptr);
    CHECK_FALSE(state.acceptResult(id + 100, state.current().revision, {})); // no such plate
    buildAll(state, true);
    REQUIRE(state.current().implant != nullptr);
    CHECK_FALSE(state.building(true));
    // The shell lies on the flat bone: between its bottom and the plate's thickness.
    const PlateSpec* spec = state.catalog().find(state.current().planned.id);
    for (const glm::vec3& p : state.current().implant->shell.positions) {
        CHECK(p.z > -0.05f);
        CHECK(p.z < spec->thickness + 0.05f);
    }
}

TEST_CASE("keeping, selecting, editing and deleting plates")
{
    auto folder = test::scratchDir("app_state_keep");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    CHECK_FALSE(state.keep()); // nothing placed
    state.setArticle("M-4322");
    REQUIRE(state.placeAt({-20, 0, 0}).ok());
    int firstId = state.current().id;
    REQUIRE(state.keep());
    CHECK(state.current().planned.id == "M-4322");
    CHECK_FALSE(state.current().placed);
    REQUIRE(state.placeAt({20, 0, 0}).ok());
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({0, 20, 0}).ok());
    REQUIRE(state.kept().size() == 2);
    CHECK(state.placedPlates().size() == 3);
    CHECK(state.takeJobs(false).size() == 2); // kept plates always get built

    state.select(1);
    CHECK(state.selected() == 1u);
    state.removeKept(0);
    CHECK(state.selected() == 0u); // the selection follows its plate
    state.select(0);
    state.makeCurrent(0); // the placed current plate is kept in its stead
    CHECK(state.current().geometry.placement.centre.x == doctest::Approx(20.0f).epsilon(1e-3));
    REQUIRE(state.kept().size() == 1);
    CHECK(state.kept()[0].geometry.placement.centre.y == doctest::Approx(20.0f).epsilon(1e-3));
    CHECK_FALSE(state.selected());
    for (const PlateSlot& slot : state.kept()) {
        CHECK(slot.id != firstId);
    }
}

TEST_CASE("a bad file leaves the work untouched")
{
    auto folder = test::scratchDir("app_state_bad");
    AppState state(builtinCatalog());
    std::filesystem::path plane = writePlane(folder);
    REQUIRE(state.openBone(plane).ok());
    REQUIRE(state.placeAt({5, 5, 0}).ok());
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({-5, -5, 0}).ok());

    test::writeBytes(folder / "broken.stl", "solid x\nfacet normal 0 0 1\nouter loop\n");
    auto bad = state.openBone(folder / "broken.stl");
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().find("broken.stl") != std::string::npos);
    test::writeBytes(folder / "broken.json", "{ \"plates\": [");
    auto badPlan = state.openPlan(folder / "broken.json", std::nullopt, nullptr);
    REQUIRE_FALSE(badPlan.ok());
    CHECK(badPlan.error().find("broken.json") != std::string::npos);

    CHECK(state.bone().source.path == plane);
    CHECK(state.kept().size() == 1);
    CHECK(state.current().placed);
    CHECK(state.current().geometry.placement.centre.x == doctest::Approx(-5.0f).epsilon(1e-3));
}

TEST_CASE("a saved plan opens again with its plates")
{
    auto folder = test::scratchDir("app_state_plan");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    state.setArticle("M-4320");
    REQUIRE(state.placeAt({-15, 10, 0}).ok());
    state.setAngle(45.0f);
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({15, -10, 0}).ok());
    REQUIRE(state.savePlan(folder / "case.json").ok());

    AppState reopened(builtinCatalog());
    std::string warning;
    REQUIRE(reopened.openPlan(folder / "case.json", std::nullopt, &warning).ok());
    CHECK(warning.empty());
    REQUIRE(reopened.kept().size() == 1);
    CHECK(reopened.kept()[0].planned.id == "M-4320");
    CHECK(angleDifference(angleOfDirection({0, 0, 1}, reopened.kept()[0].planned.direction), 45.0f) < 1e-2f);
    REQUIRE(reopened.current().placed);
    CHECK(reopened.current().geometry.placement.centre.x == doctest::Approx(15.0f).epsilon(1e-3));
    CHECK(reopened.current().geometry.placement.centre.y == doctest::Approx(-10.0f).epsilon(1e-3));
}

TEST_CASE("exporting all plates to one STL or to separate files")
{
    auto folder = test::scratchDir("app_state_export");
    AppState state(builtinCatalog());
    CHECK_FALSE(exportPlanPlates(state.planExport(), {folder / "none.stl"}).ok());
    std::filesystem::path plane = writePlane(folder);
    REQUIRE(state.openBone(plane).ok());
    CHECK(state.defaultExportPath() == folder / "plane_plates.stl");
    REQUIRE(state.placeAt({-20, 0, 0}).ok());
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({20, 0, 0}).ok()); // never built by a worker: export builds it

    auto one = exportPlanPlates(state.planExport(), {folder / "plates.stl"});
    REQUIRE(one.ok());
    REQUIRE(one->written.size() == 1);
    auto separate = exportPlanPlates(state.planExport(), {folder / "plates.stl", true});
    REQUIRE(separate.ok());
    REQUIRE(separate->written.size() == 2);
    CHECK(separate->written[0] == folder / "plates_1_M-4138.stl");
    std::size_t separateTriangles = 0;
    for (const auto& file : separate->written) {
        auto mesh = readStl(file);
        REQUIRE(mesh.ok());
        separateTriangles += mesh->triangles.size();
        Box box = boundingBox(*mesh);
        CHECK(box.min.z > -0.05f); // every plate sits on the bone, none inside it
    }
    auto all = readStl(folder / "plates.stl");
    REQUIRE(all.ok());
    CHECK(all->triangles.size() == separateTriangles);
    CHECK(separateTriangles > 0);
}

TEST_CASE("the worker builds the plates the state hands it")
{
    auto folder = test::scratchDir("app_state_worker");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    ImplantWorker worker(buildPlateJob);
    REQUIRE(state.placeAt({0, 0, 0}).ok());
    for (int notch = 0; notch < 5; ++notch) { // a burst of wheel notches
        state.turn(5.0f);
        for (PlateJobTicket& ticket : state.takeJobs(true)) {
            worker.submit(ticket.id, ticket.revision, std::move(ticket.job));
        }
    }
    worker.waitIdle();
    int accepted = 0;
    for (auto& done : worker.poll()) {
        accepted += state.acceptResult(done.key, done.revision, std::move(done.result)) ? 1 : 0;
    }
    CHECK(accepted == 1); // only the newest revision is shown
    REQUIRE(state.current().implant != nullptr);
    CHECK(state.current().builtRevision == state.current().revision);
    CHECK(state.current().implant->rings.size() ==
          static_cast<std::size_t>(state.catalog().find(state.current().planned.id)->holes()));
}

TEST_CASE("what loading a bone notes stays with the bone, for the viewer to show")
{
    auto folder = test::scratchDir("app_state_warnings");
    std::filesystem::path tiny = folder / "tiny.stl"; // 10 mm across: more likely metres or cm than mm
    REQUIRE(writeStl(tiny, test::planeMesh(10.0f, 1.0f)).ok());
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(tiny).ok());
    REQUIRE(state.bone().report.warnings.size() == 1);
    CHECK(state.bone().report.warnings[0].find("small for a bone in mm") != std::string::npos);
    CHECK(state.bone().report.likelyScale.has_value());

    REQUIRE(state.openBone(writePlane(folder)).ok()); // 100 mm: nothing to say
    CHECK(state.bone().report.warnings.empty());
}

TEST_CASE("a plan is unsaved from its first edit until it is saved or opened again")
{
    auto folder = test::scratchDir("app_state_unsaved");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    CHECK_FALSE(state.hasUnsavedChanges()); // nothing placed: nothing to lose
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    CHECK(state.hasUnsavedChanges());
    const auto path = folder / "plan.json";
    REQUIRE(state.savePlan(path).ok());
    CHECK_FALSE(state.hasUnsavedChanges());

    state.turn(5.0f);
    CHECK(state.hasUnsavedChanges());
    std::string warning;
    REQUIRE(state.openPlan(path, std::nullopt, &warning).ok());
    CHECK_FALSE(state.hasUnsavedChanges()); // as it is on disk

    REQUIRE(state.keep());
    CHECK(state.hasUnsavedChanges());
    REQUIRE(state.savePlan(path).ok());
    state.makeCurrent(0);
    CHECK(state.hasUnsavedChanges());
    REQUIRE(state.savePlan(path).ok());
    REQUIRE(state.keep());
    REQUIRE(state.savePlan(path).ok());
    state.removeKept(0);
    CHECK_FALSE(state.hasUnsavedChanges()); // no plate left that could be lost

    REQUIRE(state.placeAt({5.0f, 0.0f, 0.0f}).ok());
    CHECK(state.hasUnsavedChanges());
    REQUIRE(state.openBone(writePlane(folder)).ok()); // a new bone starts a new, empty plan
    CHECK_FALSE(state.hasUnsavedChanges());
}

TEST_CASE("a plan records the hash of its bone as it was read, and warns when the file has changed since")
{
    auto folder = test::scratchDir("app_state_hash");
    const auto bonePath = writePlane(folder);
    const auto asRead = hashBoneSource(bonePath);
    REQUIRE(asRead.ok());
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(bonePath).ok());
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    CHECK(state.toPlan().meshHash == *asRead);

    // A new threshold is the same input, rebuilt on the worker without hashing it again: the hash stays.
    auto rebuilt = loadBone({bonePath, 1.0f, std::nullopt, 1, false});
    REQUIRE(rebuilt.ok());
    rebuilt->hash.clear();
    state.replaceBone(std::move(*rebuilt));
    CHECK(state.toPlan().meshHash == *asRead);

    const auto planPath = folder / "plan.json";
    REQUIRE(state.savePlan(planPath).ok());
    std::string warning;
    AppState unchanged(builtinCatalog());
    REQUIRE(unchanged.openPlan(planPath, std::nullopt, &warning).ok());
    CHECK(warning.empty());

    REQUIRE(writeStl(bonePath, test::planeMesh(80.0f, 1.0f)).ok()); // the file changes on disk
    AppState reopened(builtinCatalog());
    REQUIRE(reopened.openPlan(planPath, std::nullopt, &warning).ok());
    CHECK(warning.find("has changed since the plan was saved") != std::string::npos);
    // The open state still holds the surface as it was read: its plan says so.
    CHECK(state.toPlan().meshHash == *asRead);
}

TEST_CASE("a plan's fracture lines stay with it through opening, saving and undo; another bone drops them")
{
    auto folder = test::scratchDir("app_state_fractures");
    Plan plan;
    recordSurfaceSource(plan, {writePlane(folder), 1.0f, std::nullopt, 1, false}, "");
    plan.fractures = {{{{0, -20, 0}, {0, 20, 0}}}};
    PlannedPlate across{"M-4138", {0, 3, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    across.across = 0;
    plan.plates = {across};
    REQUIRE(savePlan(plan, folder / "fracture.json").ok());

    AppState state(builtinCatalog());
    std::string warning;
    REQUIRE(state.openPlan(folder / "fracture.json", std::nullopt, &warning).ok());
    REQUIRE(state.savePlan(folder / "saved.json").ok());
    const auto saved = loadPlan(folder / "saved.json");
    REQUIRE_MESSAGE(saved.ok(), (saved.ok() ? "" : saved.error()));
    REQUIRE(saved->fractures.size() == 1);
    CHECK(saved->fractures[0].points == plan.fractures[0].points);
    REQUIRE(saved->plates.size() == 1);
    CHECK(saved->plates[0].across == std::optional<int>(0));
    // The worker's build counts the plate's holes against its line: M-4138's
    // four holes, two either side of x = 0.
    buildAll(state, true);
    REQUIRE(state.kept().size() == 1);
    REQUIRE(state.kept()[0].built);
    REQUIRE(state.kept()[0].built->fit);
    REQUIRE(state.kept()[0].built->fit->fracture);
    CHECK(state.kept()[0].built->fit->fracture->left == 2);
    CHECK(state.kept()[0].built->fit->fracture->right == 2);

    const PlanSnapshot before = state.snapshot();
    std::filesystem::create_directories(folder / "other");
    REQUIRE(state.openBone(writePlane(folder / "other")).ok());
    CHECK(state.toPlan().fractures.empty());
    state.restore(before);
    CHECK(state.toPlan().fractures.size() == 1);
}

} // namespace platefit
