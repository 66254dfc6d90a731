// The property test of issue 20: at random outward-facing sites and angles, the
// catalog's models in turn, every plate the pipeline builds is a physical
// plate, on the shared real skull (when present), the sample CT's surface and
// bones made hard on purpose. Each bone's counts, its commonest refusals, its
// worst plate and every broken one (as `platefit place` command lines) are
// printed and written to test-output/plate_property/<bone>.txt. The seeds are
// fixed, so a failure reproduces.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "core/stopwatch.h"
#include "planning/bone/bone.h"
#include "planning/plate_property.h"
#include "support/hard_bones.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

// Placements per bone: the issue asks for at least 500 on each skull and on
// the hard bones together.
constexpr int kSkullPlacements = 500;
constexpr int kPerHardBone = 100;
constexpr std::uint32_t kSeed = 20;
// Broken plates printed per bone; the report file holds every one.
constexpr int kBrokenShown = 12;

test::PropertyBone loaded(const std::string& name, const SurfaceSource& source,
                          const std::string& meshArguments)
{
    const Expected<Bone> bone = loadBone(source);
    REQUIRE_MESSAGE(bone.ok(), (bone.ok() ? "" : bone.error()));
    return test::PropertyBone{name, meshArguments, bone->surface};
}

void writeReport(const std::string& name, const std::string& text)
{
    const std::filesystem::path folder = test::outputDir() / "plate_property";
    std::filesystem::create_directories(folder);
    std::ofstream(folder / (name + ".txt")) << text;
}

// Places on one skull and asserts what the issue asks of a skull.
void checkSkull(const test::PropertyBone& bone, std::uint32_t seed)
{
    const Stopwatch clock;
    const test::Tally tally = test::placeAtRandom(bone, kSkullPlacements, seed);
    const std::string took = "  (" + std::to_string(int(clock.elapsedMs())) + " ms)\n";
    const std::string shown = test::report(bone, tally, kBrokenShown) + took;
    MESSAGE(shown);
    writeReport(bone.name, test::report(bone, tally) + took);
    CHECK(tally.placed == kSkullPlacements);
    CHECK(tally.brokenCount() == 0);
    // A plate that cannot follow the bone is built standing off it, not refused.
    CHECK(tally.built >= 0.9 * tally.placed);
}

} // namespace

TEST_CASE(
    "property: every plate built at 500 random sites of skull_yahoo is a physical plate, and 90% are built")
{
    const std::filesystem::path path = test::sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string()
                            << " is absent (the shared test data is not beside the checkout)");
        return;
    }
    const std::string canonical = std::filesystem::canonical(path).string();
    checkSkull(loaded("skull_yahoo", SurfaceSource{canonical}, "--mesh " + canonical), kSeed);
}

TEST_CASE(
    "property: every plate built at 500 random sites of the sample CT's surface (iso 2.9) is a physical "
    "plate, and 90% are built")
{
    const std::filesystem::path path = PLATEFIT_SAMPLE_VOLUME;
    if (path.empty() || !std::filesystem::exists(path)) {
        MESSAGE("skipped: the sample volume is missing (install libcgal-demo and re-run cmake)");
        return;
    }
    SurfaceSource source{path};
    source.iso = 2.9f;
    checkSkull(loaded("sample_ct", source, "--mesh " + path.string() + " --iso 2.9"), kSeed + 1);
}

TEST_CASE("property: every plate built at random sites of the hard bones (cracks, corners, a ridge, a thin "
          "wall, holes) is a physical plate")
{
    const Stopwatch clock;
    std::string text, shown;
    int placed = 0, broken = 0;
    std::uint32_t seed = kSeed + 2;
    for (const test::HardBone& hard : test::hardBones()) {
        const std::string path = std::filesystem::canonical(test::writeHardBone(hard)).string();
        const test::PropertyBone bone = loaded(hard.name, SurfaceSource{path}, "--mesh " + path);
        const test::Tally tally = test::placeAtRandom(bone, kPerHardBone, seed++);
        text += test::report(bone, tally);
        shown += test::report(bone, tally, kBrokenShown / 4);
        placed += tally.placed;
        broken += tally.brokenCount();
        CHECK_MESSAGE(tally.brokenCount() == 0, hard.name);
    }
    const std::string together = "hard bones together: " + std::to_string(placed) + " placed, " +
                                 std::to_string(broken) + " broken (" +
                                 std::to_string(int(clock.elapsedMs())) + " ms with building the bones)\n";
    const std::string message = shown + together;
    MESSAGE(message);
    writeReport("hard_bones", text + together);
    CHECK(placed >= 500);
    CHECK(broken == 0);
}
