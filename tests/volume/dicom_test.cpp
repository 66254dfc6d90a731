// DICOM series written slice by slice with GDCM and read back: sorting by
// position, Hounsfield units from rescale slope and intercept, a hollow sphere's
// two walls, and the folders a reader must refuse (two series, missing slices).
#include <doctest/doctest.h>

#include <algorithm>
#include <functional>

#include "cli/cli.h"
#include "cli/cli_runner.h"
#include "mesh/mesh_topology.h"
#include "support/test_files.h"
#include "support/volume_writers.h"
#include "surface_checks.h"
#include "volume/isosurface.h"

using namespace platefit;

namespace {

// Bone of 1000 HU where field is positive, air (-1000 HU) elsewhere, in coronal
// slices; centre is a point of the grid with some 14 mm of it on every side.
Volume ctVolume(glm::vec3& centre,
                const std::function<std::function<float(glm::vec3)>(glm::vec3)>& fieldAbout)
{
    const glm::mat3 direction(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0)); // coronal slices
    const glm::vec3 spacing(0.7f, 0.8f, 1.5f);
    const glm::vec3 origin(-20.0f, 30.0f, -15.0f);
    centre = origin + direction * (glm::vec3(21.2f, 18.7f, 10.3f) * spacing);
    const auto field = fieldAbout(centre);
    return test::sampleVolume(glm::ivec3(42, 38, 21), spacing, origin, direction, [&](glm::vec3 p) {
        return std::clamp(300.0f + 200.0f * field(p), -1000.0f, 1000.0f);
    });
}

// A "skull" of 1000 HU in air (-1000 HU), a ball of radius 12 mm.
Volume ctBall(glm::vec3& centre)
{
    return ctVolume(centre, [](glm::vec3 c) { return test::ballField(c, 12.0f); });
}

} // namespace

TEST_CASE("a DICOM series written with GDCM reads back in Hounsfield units where it was")
{
    glm::vec3 centre;
    const Volume written = ctBall(centre);
    const std::filesystem::path folder = test::scratchDir("volume/dicom_series");
    test::writeDicomSeries(folder, written, "1.2.826.0.1.3680043.2.1125.1.1", 0.5f, -1024.0f);
    // File names in no particular order: the reader must sort by Image Position (Patient).
    for (int k = 0; k < written.dims.z; ++k) {
        std::filesystem::rename(folder / ("slice" + std::to_string(1000 + k) + ".dcm"),
                                folder / ("img" + std::to_string((k * 13) % written.dims.z) + "x.dcm"));
    }

    const Expected<Volume> read = readVolume(folder);
    REQUIRE_MESSAGE(read.ok(), (read.ok() ? "" : read.error()));
    CHECK(read->dims == written.dims);
    CHECK(read->spacing.x == doctest::Approx(0.7f));
    CHECK(read->spacing.y == doctest::Approx(0.8f));
    CHECK(read->spacing.z == doctest::Approx(1.5f).epsilon(1e-4));
    CHECK(glm::distance(read->origin, written.origin) < 1e-3f);
    // The far corner lands where the writer put it.
    const glm::vec3 corner(41, 37, 20);
    CHECK(glm::distance(read->toWorld(corner), written.toWorld(corner)) < 1e-3f);
    // HU values survive the slope of 0.5 and intercept of -1024 to within the slope.
    float worst = 0.0f;
    for (std::size_t v = 0; v < written.values.size(); ++v) {
        worst = std::max(worst, std::fabs(read->values[v] - written.values[v]));
    }
    CHECK(worst <= 0.26f);
    CHECK(read->at(21, 19, 10) > 900.0f);
    CHECK(read->at(0, 0, 0) == doctest::Approx(-1000.0f));

    const Isosurface s = extractIsosurface(*read, {300.0f});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(check.closedOutward());
    CHECK(test::worstSphereDistance(s.mesh, centre, {12.0f}) < 0.5f * 1.5f);
    CHECK(check.volume == doctest::Approx(test::ballVolume(12.0f)).epsilon(0.03));
}

TEST_CASE("a hollow sphere as a DICOM series: both walls, closed, with --all-pieces")
{
    glm::vec3 centre;
    const Volume written = ctVolume(centre, [](glm::vec3 c) { return test::shellField(c, 6.0f, 12.0f); });
    const std::filesystem::path folder = test::scratchDir("volume/dicom_shell");
    test::writeDicomSeries(folder / "series", written, "1.2.826.0.1.3680043.2.1125.1.2", 0.5f, -1024.0f);
    const std::string out = (folder / "shell.stl").string();
    const auto run = test::runPlatefit(
        {"convert", (folder / "series").string(), "--iso", "bone", "--all-pieces", "-o", out, "--check"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(test::contains(run.out, "2 pieces, closed"));

    const Expected<LoadedMesh> shell = loadMesh(out);
    REQUIRE(shell.ok());
    const ShellCheck check = checkShell(shell->mesh);
    CHECK(check.closedOutward());
    CHECK(check.components == 2);
    CHECK(test::worstSphereDistance(shell->mesh, centre, {6.0f, 12.0f}) < 0.5f * 1.5f);
    CHECK(check.volume == doctest::Approx(test::ballVolume(12.0f) - test::ballVolume(6.0f)).epsilon(0.03));
}

TEST_CASE("a slice file stands for its folder")
{
    glm::vec3 centre;
    const std::filesystem::path folder = test::scratchDir("volume/dicom_file");
    test::writeDicomSeries(folder, ctBall(centre), "1.2.3.4");
    const Expected<Volume> read = readVolume(folder / "slice1005.dcm");
    REQUIRE(read.ok());
    CHECK(read->dims.z == 21);
}

TEST_CASE("a folder with two series is refused and both are named")
{
    glm::vec3 centre;
    const Volume v = ctBall(centre);
    const std::filesystem::path folder = test::scratchDir("volume/dicom_mixed");
    test::writeDicomSeries(folder, v, "1.2.3.4.100", 1.0f, -1024.0f, "a");
    test::writeDicomSeries(folder, v, "1.2.3.4.200", 1.0f, -1024.0f, "b");
    const Expected<Volume> read = readVolume(folder);
    REQUIRE_FALSE(read.ok());
    CHECK(read.error().find("2 series") != std::string::npos);
    CHECK(read.error().find("1.2.3.4.100") != std::string::npos);
    CHECK(read.error().find("1.2.3.4.200") != std::string::npos);
}

TEST_CASE("missing slices are reported with the files on either side")
{
    glm::vec3 centre;
    const std::filesystem::path folder = test::scratchDir("volume/dicom_missing");
    test::writeDicomSeries(folder, ctBall(centre), "1.2.3.4");
    std::filesystem::remove(folder / "slice1007.dcm");
    std::filesystem::remove(folder / "slice1008.dcm");
    const Expected<Volume> read = readVolume(folder);
    REQUIRE_FALSE(read.ok());
    CHECK(read.error().find("missing between slice1006.dcm and slice1009.dcm") != std::string::npos);
    CHECK(read.error().find("2 slices missing") != std::string::npos);
}

TEST_CASE("a folder without DICOM slices is refused")
{
    const std::filesystem::path folder = test::scratchDir("volume/dicom_empty");
    test::writeBytes(folder / "notes.txt", "not an image");
    const Expected<Volume> read = readVolume(folder);
    REQUIRE_FALSE(read.ok());
    CHECK(read.error().find("no DICOM image slices") != std::string::npos);
}
