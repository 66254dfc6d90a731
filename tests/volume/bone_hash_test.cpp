// The hash a plan keeps of its bone's input covers every file the surface is
// made from: each slice of a DICOM folder, the data file of a .mhd or .nhdr
// header; a single file keeps the hash it always had.
#include <doctest/doctest.h>

#include "cli/cli.h"
#include "cli/cli_runner.h"
#include "planning/bone/detail/bone_hash.h"
#include "support/test_files.h"
#include "support/volume_writers.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

namespace {

const glm::vec3 centre(0.0f, 0.0f, 0.0f);

// A CT-like ball of 1000 HU, radius 10 mm, in air, 1 mm voxels.
Volume ctBall()
{
    const auto ball = test::ballField(centre, 10.0f);
    return test::sampleVolume(
        glm::ivec3(28), glm::vec3(1.0f), centre - glm::vec3(13.5f), glm::mat3(1.0f),
        [&](glm::vec3 p) { return std::clamp(300.0f + 200.0f * ball(p), -1000.0f, 1000.0f); });
}

std::string hashOf(const std::filesystem::path& path)
{
    const Expected<std::string> hash = hashBoneSource(path);
    REQUIRE_MESSAGE(hash.ok(), (hash.ok() ? "" : hash.error()));
    return *hash;
}

// Flips the bits of one byte near the end of a file (in a slice: its pixel data).
void changeByteNearEnd(const std::filesystem::path& path)
{
    std::string bytes = test::readAll(path);
    REQUIRE(bytes.size() > 16);
    bytes[bytes.size() - 8] = static_cast<char>(~bytes[bytes.size() - 8]);
    test::writeBytes(path, bytes);
}

} // namespace

TEST_CASE("a DICOM folder's hash changes with any slice and stays for unchanged slices")
{
    const std::filesystem::path folder = test::scratchDir("volume/hash_dicom");
    test::writeDicomSeries(folder, ctBall(), "1.2.3.4");
    const std::string original = hashOf(folder);
    CHECK(original.size() == 16);
    CHECK(hashOf(folder) == original);
    CHECK(hashOf(folder / "slice1005.dcm") == original); // a slice file stands for its folder
    CHECK(original != hashFile(folder / "slice1000.dcm").value());

    const std::string slice = test::readAll(folder / "slice1013.dcm");
    changeByteNearEnd(folder / "slice1013.dcm");
    const std::string changed = hashOf(folder);
    CHECK(changed != original);
    test::writeBytes(folder / "slice1013.dcm", slice);
    CHECK(hashOf(folder) == original);

    std::filesystem::rename(folder / "slice1013.dcm", folder / "renamed.dcm");
    CHECK(hashOf(folder) != original);
    CHECK(hashOf(folder) != changed);
}

TEST_CASE("a .mhd or .nhdr header's hash covers its data file; one file keeps hashFile's hash")
{
    const Volume ball = ctBall();
    const std::filesystem::path dir = test::scratchDir("volume/hash_detached");
    std::filesystem::create_directories(dir / "mhd");
    std::filesystem::create_directories(dir / "nhdr");
    test::writeMetaImage(dir / "mhd" / "v.mhd", ball, {});
    test::writeNrrd(dir / "nhdr" / "v.nhdr", ball, {}, false, true);
    for (const std::filesystem::path& header : {dir / "mhd" / "v.mhd", dir / "nhdr" / "v.nhdr"}) {
        CAPTURE(header);
        const std::filesystem::path data = header.parent_path() / "v.raw";
        REQUIRE(std::filesystem::exists(data));
        const std::string original = hashOf(header);
        CHECK(hashOf(header) == original);
        CHECK(original != hashFile(header).value()); // more than the header
        const std::string headerText = test::readAll(header);
        changeByteNearEnd(data);
        CHECK(test::readAll(header) == headerText);
        CHECK(hashOf(header) != original);
        std::filesystem::remove(data);
        const Expected<std::string> missing = hashBoneSource(header);
        REQUIRE_FALSE(missing.ok());
        CHECK(contains(missing.error(), "v.raw"));
    }

    test::writeNrrd(dir / "attached.nrrd", ball, {});
    test::writeMetaImage(dir / "inline.mha", ball, {}, true);
    test::writeBytes(dir / "bone.stl", "foobar");
    for (const char* single : {"attached.nrrd", "inline.mha", "bone.stl"}) {
        CAPTURE(single);
        CHECK(hashOf(dir / single) == hashFile(dir / single).value());
    }
    CHECK(hashOf(dir / "bone.stl") == "85944171f73967e8"); // FNV-1a 64 of "foobar"
}

TEST_CASE("export warns when a slice of the plan's DICOM folder changed since the plan was saved")
{
    const std::filesystem::path dir = test::scratchDir("volume/hash_export");
    const std::filesystem::path folder = dir / "series";
    test::writeDicomSeries(folder, ctBall(), "1.2.3.4");
    const std::string plan = (dir / "plan.json").string();
    const std::string out = (dir / "plates.stl").string();
    const auto placed = runPlatefit({"place", "--mesh", folder.string(), "--iso", "bone", "--plate", "M-4138",
                                     "--center", "0,0,12", "--save-plan", plan});
    REQUIRE_MESSAGE(placed.code == ExitOk, placed.err);
    const auto unchanged = runPlatefit({"export", "--plan", plan, "--out", out});
    REQUIRE_MESSAGE(unchanged.code == ExitOk, unchanged.err);
    CHECK_FALSE(contains(unchanged.err, "has changed"));

    changeByteNearEnd(folder / "slice1001.dcm"); // an edge slice, in the air: the surface stays
    const auto changed = runPlatefit({"export", "--plan", plan, "--out", out});
    REQUIRE_MESSAGE(changed.code == ExitOk, changed.err);
    CHECK(contains(changed.err, "has changed since the plan was saved"));
}
