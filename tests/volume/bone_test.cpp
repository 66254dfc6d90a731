// One home for the bone (planning/bone.h): surface files pass through the mesh
// reader, volumes need a threshold and become their isosurface; the CLI's
// `convert`, `bench-volume` and --mesh VOLUME --iso use it.
#include <doctest/doctest.h>

#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli/cli_runner.h"
#include "mesh/mesh_topology.h"
#include "planning/bone/bone.h"
#include "planning/bone/detail/bone_hash.h"
#include "planning/bone/surface.h"
#include "planning/plan/plan.h"
#include "support/test_files.h"
#include "support/test_meshes.h"
#include "support/volume_writers.h"
#include "surface_checks.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

namespace {

const glm::vec3 centre(10.0f, -20.0f, 30.0f);

// A CT-like shell in HU: bone (1000 HU) between radii 12 and 20 mm, air elsewhere.
std::filesystem::path writeCtShell(const std::filesystem::path& dir)
{
    const auto shell = test::shellField(centre, 12.0f, 20.0f);
    const Volume v = test::sampleVolume(
        glm::ivec3(48), glm::vec3(1.0f), centre - glm::vec3(23.5f), glm::mat3(1.0f),
        [&](glm::vec3 p) { return std::clamp(300.0f + 150.0f * shell(p), -1000.0f, 1000.0f); });
    const std::filesystem::path path = dir / "shell.nrrd";
    test::writeNrrd(path, v, {VoxelType::Int16, 1, 0});
    return path;
}

SurfaceSource source(const std::filesystem::path& path, std::optional<float> iso, int step = 1,
                     bool allPieces = false, float scale = 1.0f)
{
    return SurfaceSource{path, scale, iso, step, allPieces};
}

// The bone of a volume already in memory, as the viewer makes it at each threshold.
Expected<Bone> volumeBone(const Volume& volume, const SurfaceSource& from)
{
    return boneFromVolume({std::make_shared<const Volume>(volume), isoRange(volume), ""}, from);
}

std::string pointText(glm::vec3 p)
{
    return std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z);
}

// How far p is from the surface built from source.
float distanceToSurface(const SurfaceSource& from, glm::vec3 p)
{
    Expected<LoadedMesh> loaded = loadBoneMesh(from);
    REQUIRE(loaded.ok());
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(loaded->mesh)));
    REQUIRE(surface.ok());
    const auto hit = (*surface)->closestPoint(p);
    REQUIRE(hit.has_value());
    return glm::distance(hit->point, p);
}

} // namespace

TEST_CASE("thresholds are numbers or the bone presets")
{
    CHECK(*parseThreshold("bone") == doctest::Approx(300.0f));
    CHECK(*parseThreshold("dense-bone") == doctest::Approx(700.0f));
    CHECK(*parseThreshold("-250.5") == doctest::Approx(-250.5f));
    for (const char* bad : {"", "soft", "3x", "nan", "inf"}) {
        CHECK_FALSE(parseThreshold(bad).ok());
    }
}

TEST_CASE("a volume becomes its bone surface, the largest piece unless all are asked for")
{
    const std::filesystem::path path = writeCtShell(test::scratchDir("volume/bone_source"));
    const Expected<LoadedMesh> none = loadBoneMesh(source(path, std::nullopt));
    REQUIRE_FALSE(none.ok());
    CHECK(contains(none.error(), "is a CT volume: it needs a bone threshold"));

    const Expected<LoadedMesh> outer = loadBoneMesh(source(path, boneHu));
    REQUIRE_MESSAGE(outer.ok(), (outer.ok() ? "" : outer.error()));
    CHECK(checkShell(outer->mesh).closedOutward());
    CHECK(checkShell(outer->mesh).components == 1);
    CHECK(test::worstSphereDistance(outer->mesh, centre, {20.0f}) < 0.5f);
    CHECK(outer->report.trianglesRead == outer->mesh.triangles.size());
    REQUIRE(outer->report.warnings.size() == 1);
    CHECK(contains(outer->report.warnings[0], "largest of 2 pieces"));
    CHECK(outer->report.piecesDropped == 1);

    const Expected<LoadedMesh> both = loadBoneMesh(source(path, boneHu, 1, true));
    REQUIRE(both.ok());
    CHECK(checkShell(both->mesh).components == 2);
    CHECK(both->report.warnings.empty());

    const Expected<LoadedMesh> doubled = loadBoneMesh(source(path, boneHu, 2, false, 2.0f));
    REQUIRE(doubled.ok());
    CHECK(doubled->mesh.triangles.size() * 3 < outer->mesh.triangles.size());
    CHECK(test::worstSphereDistance(doubled->mesh, 2.0f * centre, {40.0f}) < 2.0f);

    const Expected<LoadedMesh> above = loadBoneMesh(source(path, 5000.0f));
    REQUIRE_FALSE(above.ok());
    CHECK(contains(above.error(), "no surface at threshold 5000"));
    CHECK_FALSE(loadBoneMesh(source(path, boneHu, 0)).ok());
}

TEST_CASE("a volume's surface is checked as a surface file is: degenerate triangles, a size for --scale")
{
    // Balls of radius 5 mm (about 17 mm across: small for a bone) and 20 mm, in 0.5 mm voxels.
    const auto ball = [](float radius) {
        return test::sampleVolume(glm::ivec3(int(4.0f * radius) + 8), glm::vec3(0.5f),
                                  glm::vec3(-radius - 2.0f), glm::mat3(1.0f), test::ballField({}, radius));
    };
    const Volume tiny = ball(5.0f);
    const Expected<Bone> small = volumeBone(tiny, source("tiny.nrrd", 0.0f));
    REQUIRE(small.ok());
    CHECK(small->report.degenerateRemoved == 0);
    CHECK(small->mesh().triangles.size() == small->report.trianglesRead);
    REQUIRE(small->report.warnings.size() == 1);
    CHECK(contains(small->report.warnings[0], "'tiny.nrrd' is 17."));
    CHECK(contains(small->report.warnings[0], "small for a bone in mm"));
    CHECK(small->report.likelyScale == 10.0f);
    // Scaled to cm, it is a plausible bone.
    const Expected<Bone> scaled = volumeBone(tiny, source("tiny.nrrd", 0.0f, 1, false, 10.0f));
    REQUIRE(scaled.ok());
    CHECK(scaled->report.warnings.empty());
    CHECK(boundingBox(scaled->mesh()).diagonal() == doctest::Approx(173.2f).epsilon(0.03));

    const Expected<Bone> normal = volumeBone(ball(20.0f), source("ball.nrrd", 0.0f));
    REQUIRE(normal.ok());
    CHECK(normal->report.warnings.empty());
    CHECK(normal->report.degenerateRemoved == 0);
}

TEST_CASE("a long integer-valued volume keeps its tiniest triangles through those checks and stays closed")
{
    // A rod 1500 voxels long with whole-number values, many exactly at the
    // threshold: their vertices sit as close to a voxel as the extraction
    // allows, and the surface is long enough that a margin of 0.1% of a voxel
    // made triangles the degenerate check removed.
    const Volume rod =
        test::sampleVolume({1500, 9, 9}, glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f), [](glm::vec3 p) {
            const float r = glm::length(glm::vec2(p.y - 4.0f, p.z - 4.0f));
            return p.x > 2.0f && p.x < 1497.0f ? std::round(3.0f - r) : -3.0f;
        });
    const Expected<Bone> surface = volumeBone(rod, source("rod.nrrd", 0.0f));
    REQUIRE(surface.ok());
    CHECK(boundingBox(surface->mesh()).diagonal() > 1490.0f);
    CHECK(surface->report.degenerateRemoved == 0);
    CHECK(checkShell(surface->mesh()).closedOutward());
}

TEST_CASE("a surface file passes through the mesh reader; a threshold given for it is dropped")
{
    const std::filesystem::path dir = test::scratchDir("volume/bone_source_stl");
    REQUIRE(writeStl(dir / "box.stl", test::boxMesh({0, 0, 0}, {30, 40, 50})).ok());
    const Expected<LoadedMesh> box = loadBoneMesh(source(dir / "box.stl", boneHu));
    REQUIRE(box.ok());
    CHECK(box->mesh.triangles.size() == 12);
    CHECK(box->report.warnings.size() == 1);
    CHECK(contains(box->report.warnings.back(), "a surface, not a CT volume: the bone threshold is ignored"));

    const Expected<Bone> bone = loadBone(source(dir / "box.stl", boneHu));
    REQUIRE(bone.ok());
    CHECK_FALSE(bone->source.iso.has_value()); // a plan on it records no threshold
    CHECK_FALSE(bone->volume.has_value());
    CHECK(bone->hash == hashBoneSource(dir / "box.stl").value());
    CHECK(bone->mesh().triangles.size() == 12);
}

TEST_CASE("platefit convert writes the bone surface as STL")
{
    const std::filesystem::path dir = test::scratchDir("volume/convert");
    const std::string volume = writeCtShell(dir).string();
    const std::string out = (dir / "bone.stl").string();
    const auto run = runPlatefit({"convert", volume, "--iso", "bone", "-o", out, "--check"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.out, "1 piece, closed"));
    CHECK(contains(run.err, "largest of 2 pieces"));
    const Expected<LoadedMesh> written = loadMesh(out);
    REQUIRE(written.ok());
    CHECK(checkShell(written->mesh).closedOutward());
    CHECK(test::worstSphereDistance(written->mesh, centre, {20.0f}) < 0.5f);

    const auto all = runPlatefit(
        {"convert", volume, "--iso", "300", "--all-pieces", "--step", "2", "--out", out, "--check"});
    REQUIRE_MESSAGE(all.code == ExitOk, all.err);
    CHECK(contains(all.out, "2 pieces, closed"));
    // Without --check the edges are not counted: the line says nothing of pieces.
    const auto unchecked = runPlatefit({"convert", volume, "--iso", "300", "--out", out});
    REQUIRE_MESSAGE(unchecked.code == ExitOk, unchecked.err);
    CHECK(contains(unchecked.out, " triangles, "));
    CHECK_FALSE(contains(unchecked.out, "piece"));

    CHECK(runPlatefit({"convert", volume, "-o", out}).code == ExitUsage);
    CHECK(runPlatefit({"convert", volume, "--iso", "bone"}).code == ExitUsage);
    CHECK(runPlatefit({"convert", volume, "--iso", "soft", "-o", out}).code == ExitUsage);
    CHECK(runPlatefit({"convert", volume, "--iso", "bone", "--step", "0", "-o", out}).code == ExitUsage);
    CHECK(runPlatefit({"convert", "--iso", "bone", "-o", out}).code == ExitUsage);
    CHECK(runPlatefit({"convert", (dir / "x.stl").string(), "--iso", "bone", "-o", out}).code == ExitUsage);
    const auto missing = runPlatefit({"convert", (dir / "none.nrrd").string(), "--iso", "bone", "-o", out});
    CHECK(missing.code == ExitBadInput);
    CHECK(contains(missing.err, "none.nrrd"));
}

TEST_CASE("--mesh accepts a volume with --iso")
{
    const std::filesystem::path dir = test::scratchDir("volume/place_volume");
    const std::string volume = writeCtShell(dir).string();
    const std::string top =
        std::to_string(centre.x) + "," + std::to_string(centre.y) + "," + std::to_string(centre.z + 20.0f);
    const auto placed = runPlatefit({"place", "--mesh", volume, "--iso", "bone", "--plate", "M-4138",
                                     "--center", top, "--out", (dir / "plate.stl").string()});
    CHECK_MESSAGE(placed.code == ExitOk, placed.err);
    CHECK(std::filesystem::exists(dir / "plate.stl"));
    const auto noIso = runPlatefit({"place", "--mesh", volume, "--plate", "M-4138", "--center", top});
    // A volume needs its threshold before anything is read: a usage error.
    CHECK(noIso.code == ExitUsage);
    CHECK(contains(noIso.err, "pass --iso"));
}

TEST_CASE("a threshold given as bone and as 300 gives the same plan")
{
    const std::filesystem::path dir = test::scratchDir("volume/plan_threshold_words");
    const std::string volume = writeCtShell(dir).string();
    const std::string top = pointText(centre + glm::vec3(0.0f, 0.0f, 20.0f));
    std::string saved[2];
    const char* thresholds[2] = {"bone", "300"};
    for (int i = 0; i < 2; ++i) {
        const auto plan = dir / (std::string("plan_") + thresholds[i] + ".json");
        const auto placed = runPlatefit({"place", "--mesh", volume, "--iso", thresholds[i], "--plate",
                                         "M-4138", "--center", top, "--save-plan", plan.string()});
        REQUIRE_MESSAGE(placed.code == ExitOk, placed.err);
        std::ifstream in(plan);
        saved[i].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    CHECK(saved[0] == saved[1]);
    CHECK(contains(saved[0], R"("iso": 300.0)"));
}

TEST_CASE("the CLI names the option that answers a loading warning")
{
    const std::filesystem::path dir = test::scratchDir("volume/convert_hints");
    // A ball of radius 5 in 0.5 mm voxels: 17 mm across, small for a bone in mm, plausible in cm.
    const Volume tiny = test::sampleVolume(glm::ivec3(28), glm::vec3(0.5f), glm::vec3(-7.0f), glm::mat3(1.0f),
                                           test::ballField({}, 5.0f));
    test::writeNrrd(dir / "tiny.nrrd", tiny, {VoxelType::Float32, 1, 0});
    const auto run = runPlatefit(
        {"convert", (dir / "tiny.nrrd").string(), "--iso", "0", "-o", (dir / "tiny.stl").string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.err, "small for a bone in mm; it may be in cm"));
    CHECK(contains(run.err, "hint: load it with --scale 10 to convert it to mm"));

    const auto pieces = runPlatefit(
        {"convert", writeCtShell(dir).string(), "--iso", "bone", "-o", (dir / "shell.stl").string()});
    REQUIRE_MESSAGE(pieces.code == ExitOk, pieces.err);
    CHECK(contains(pieces.err, "hint: use --all-pieces"));
}

TEST_CASE("a plan placed at step 2 on every piece exports the plate on that same surface")
{
    const std::filesystem::path dir = test::scratchDir("volume/plan_step_pieces");
    const std::filesystem::path volume = writeCtShell(dir);
    // Just inside the cavity: the inner sphere (radius 12) is nearest, and it is
    // only there when every piece is kept.
    const std::string inside = pointText(centre + glm::vec3(0.0f, 0.0f, 11.0f));
    const std::string plan = (dir / "plan.json").string();
    const auto placed =
        runPlatefit({"place", "--mesh", volume.string(), "--iso", "bone", "--step", "2", "--all-pieces",
                     "--plate", "M-4138", "--center", inside, "--out", (dir / "placed.stl").string(),
                     "--json", (dir / "report.json").string(), "--save-plan", plan});
    REQUIRE_MESSAGE(placed.code == ExitOk, placed.err);

    const Expected<Plan> saved = loadPlan(plan);
    REQUIRE(saved.ok());
    CHECK(saved->meshStep == 2);
    CHECK(saved->meshAllPieces);
    REQUIRE(saved->plates.size() == 1);
    const glm::vec3 plateCentre = saved->plates[0].centre;
    CHECK(glm::distance(plateCentre, centre) == doctest::Approx(12.0f).epsilon(0.05));
    CHECK(distanceToSurface(source(volume, boneHu, 2, true), plateCentre) < 1e-3f);
    // The full-resolution largest piece is the outer sphere, far from the plate.
    CHECK(distanceToSurface(source(volume, boneHu), plateCentre) > 5.0f);

    const auto exported = runPlatefit({"export", "--plan", plan, "--out", (dir / "exported.stl").string()});
    REQUIRE_MESSAGE(exported.code == ExitOk, exported.err);
    const Expected<TriMesh> before = readStl(dir / "placed.stl");
    const Expected<TriMesh> after = readStl(dir / "exported.stl");
    REQUIRE(before.ok());
    REQUIRE(after.ok());
    REQUIRE(after->positions.size() == before->positions.size());
    float worst = 0.0f;
    for (std::size_t v = 0; v < before->positions.size(); ++v) {
        worst = std::max(worst, glm::distance(before->positions[v], after->positions[v]));
    }
    CHECK(worst < 1e-3f);
    // The place report's rings are on the inner sphere's side, where the exported
    // plate is. A plate 23 mm long cannot lie on a cavity wall of 12 mm radius
    // (each of its bars bends at most 19 degrees): it spans the cavity, and the
    // screw through each hole would enter the inner sphere's wall.
    std::ifstream reportFile(dir / "report.json");
    const nlohmann::json report = nlohmann::json::parse(reportFile);
    REQUIRE(report["rings"].size() == 4);
    const auto vec3 = [](const nlohmann::json& v) {
        return glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
    };
    for (const auto& ring : report["rings"]) {
        const glm::vec3 ringCentre = vec3(ring["center"]);
        CHECK(glm::distance(ringCentre, centre) < 12.0f);
        const glm::vec3 entry = ringCentre + ring["gap_mm"].get<float>() * vec3(ring["screw_axis"]);
        CHECK(glm::distance(entry, centre) == doctest::Approx(12.0f).epsilon(0.05));
        float nearest = std::numeric_limits<float>::infinity();
        for (const glm::vec3& p : after->positions) {
            nearest = std::min(nearest, glm::distance(p, ringCentre));
        }
        CHECK(nearest < 3.0f); // a ring's corners are within its 2.5 mm radius and 1 mm thickness
    }
}

TEST_CASE("platefit convert opens the sample skull")
{
    const std::filesystem::path sample = PLATEFIT_SAMPLE_VOLUME;
    if (sample.empty() || !std::filesystem::exists(sample)) {
        MESSAGE("skipped: the sample volume is missing (install libcgal-demo and re-run cmake)");
        return;
    }
    const std::string out = (test::scratchDir("volume/convert_sample") / "skull.stl").string();
    const auto run = runPlatefit({"convert", sample.string(), "--iso", "2.9", "-o", out, "--check"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.out, "1 piece, closed"));
}

TEST_CASE("bench-volume times a small synthetic CT")
{
    const std::filesystem::path dir = test::scratchDir("volume/bench");
    const auto run =
        runPlatefit({"bench-volume", "--size", "96,80,40", "--runs", "1", "--scratch", dir.string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    for (const char* row : {"read NRRD", "isosurface", "read + isosurface", "voxels/s", "triangles/s"}) {
        CHECK_MESSAGE(contains(run.out, row), row);
    }
    CHECK_FALSE(std::filesystem::exists(dir / "platefit_bench_volume.nrrd"));
    CHECK(runPlatefit({"bench-volume", "--size", "1,2,3"}).code == ExitUsage);
    CHECK(runPlatefit({"bench-volume", "--runs", "0"}).code == ExitUsage);
}

TEST_CASE("a suggested threshold: bone for CT in HU, the middle of the range otherwise")
{
    const IsoRange ball = isoRange(test::sampleVolume({81, 81, 81}, glm::vec3(1.0f), glm::vec3(-40.0f),
                                                      glm::mat3(1.0f), test::ballField({}, 30.0f)));
    CHECK(ball.high == doctest::Approx(30.0f));
    CHECK(ball.low < -30.0f);
    CHECK(ball.suggested == doctest::Approx(0.5f * (ball.low + ball.high)));

    const Volume ct = test::sampleVolume({8, 8, 8}, glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                                         [](glm::vec3 p) { return p.x < 4.0f ? -1000.0f : 1500.0f; });
    CHECK(isoRange(ct).suggested == boneHu);
}
