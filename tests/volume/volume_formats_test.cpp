// A ball and a shell written in every format and voxel type, read back and turned
// into surfaces that must match the analytic spheres; plus the world transform.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "mesh/mesh_topology.h"
#include "support/test_files.h"
#include "support/volume_writers.h"
#include "surface_checks.h"
#include "volume/isosurface.h"

using namespace platefit;

namespace {

enum class Format {
    Nrrd,
    NrrdGzip,
    Nhdr,
    NhdrGzip,
    Nifti,
    NiftiGzip,
    NiftiQform,
    Mhd,
    MhdZlib,
    Mha,
    Inr,
    InrGzip
};

struct FormatCase {
    const char* name;
    Format format;
    test::Encoding encoding;
};

// INR stores only the spacing: its grid starts at the world origin.
bool hasFrame(const FormatCase& c) { return c.format != Format::Inr && c.format != Format::InrGzip; }

glm::vec3 ballCentre(const FormatCase& c)
{
    return hasFrame(c) ? glm::vec3(-40.0f, 12.5f, 80.0f) : glm::vec3(23.3f, 22.8f, 25.6f);
}

// Rotated about z by 30 degrees, anisotropic and translated where the format has room for it.
Volume grid(const FormatCase& c, const std::function<float(glm::vec3)>& field)
{
    const float a = std::numbers::pi_v<float> / 6.0f;
    const glm::mat3 rotation(glm::vec3(std::cos(a), std::sin(a), 0), glm::vec3(-std::sin(a), std::cos(a), 0),
                             glm::vec3(0, 0, 1));
    if (!hasFrame(c)) {
        return test::sampleVolume(glm::ivec3(47), glm::vec3(1.0f, 1.0f, 1.1f), glm::vec3(0.0f),
                                  glm::mat3(1.0f), field);
    }
    const glm::vec3 spacing(0.9f, 1.0f, 1.2f);
    const glm::mat3 direction = rotation;
    // The grid's middle lands near the ball's centre.
    const glm::vec3 origin =
        ballCentre(c) - direction * (0.5f * glm::vec3(46.0f) * spacing) + glm::vec3(0.31f, -0.22f, 0.17f);
    return test::sampleVolume(glm::ivec3(47), spacing, origin, direction, field);
}

std::filesystem::path write(const FormatCase& c, const Volume& v, const std::string& stem)
{
    const std::filesystem::path dir = test::scratchDir(std::string("volume/formats_") + c.name + "_" + stem);
    switch (c.format) {
    case Format::Nrrd: test::writeNrrd(dir / "v.nrrd", v, c.encoding); return dir / "v.nrrd";
    case Format::NrrdGzip: test::writeNrrd(dir / "v.nrrd", v, c.encoding, true); return dir / "v.nrrd";
    case Format::Nhdr: test::writeNrrd(dir / "v.nhdr", v, c.encoding, false, true); return dir / "v.nhdr";
    case Format::NhdrGzip: test::writeNrrd(dir / "v.nhdr", v, c.encoding, true, true); return dir / "v.nhdr";
    case Format::Nifti: test::writeNifti(dir / "v.nii", v, c.encoding); return dir / "v.nii";
    case Format::NiftiGzip: test::writeNifti(dir / "v.nii.gz", v, c.encoding, true); return dir / "v.nii.gz";
    case Format::NiftiQform:
        test::writeNifti(dir / "v.nii", v, c.encoding, false, true);
        return dir / "v.nii";
    case Format::Mhd: test::writeMetaImage(dir / "v.mhd", v, c.encoding); return dir / "v.mhd";
    case Format::MhdZlib: test::writeMetaImage(dir / "v.mhd", v, c.encoding, true); return dir / "v.mhd";
    case Format::Mha: test::writeMetaImage(dir / "v.mha", v, c.encoding, true); return dir / "v.mha";
    case Format::Inr: test::writeInr(dir / "v.inr", v, c.encoding); return dir / "v.inr";
    case Format::InrGzip: test::writeInr(dir / "v.inr.gz", v, c.encoding, true); return dir / "v.inr.gz";
    }
    return {};
}

using VT = VoxelType;
const FormatCase formatCases[] = {
    {"nrrd-int16", Format::Nrrd, {VT::Int16, 100, 0}},
    {"nrrd-gzip-uint16-big", Format::NrrdGzip, {VT::UInt16, 100, 3000, true}},
    {"nhdr-float", Format::Nhdr, {VT::Float32, 1, 0}},
    {"nhdr-gzip-int32", Format::NhdrGzip, {VT::Int32, 1000, -500}},
    {"nifti-int16", Format::Nifti, {VT::Int16, 100, 300}},
    {"nifti-gzip-double", Format::NiftiGzip, {VT::Float64, 1, 0}},
    {"nifti-qform-uint8", Format::NiftiQform, {VT::UInt8, 5, 128}},
    {"mhd-int8", Format::Mhd, {VT::Int8, 5, 0}},
    {"mhd-zlib-uint32", Format::MhdZlib, {VT::UInt32, 100, 5000}},
    {"mha-zlib-float-big", Format::Mha, {VT::Float32, 1, 0, true}},
    {"inr-float", Format::Inr, {VT::Float32, 1, 2.9f}},
    {"inr-gzip-int16-big", Format::InrGzip, {VT::Int16, 100, 0, true}},
};

} // namespace

TEST_CASE("every format and voxel type gives back the ball and the shell")
{
    for (const FormatCase& c : formatCases) {
        const std::string name = c.name;
        CAPTURE(name);
        const glm::vec3 centre = ballCentre(c);
        const float iso = c.encoding.offset;
        const std::filesystem::path ballPath = write(c, grid(c, test::ballField(centre, 18.0f)), "ball");
        const Expected<Volume> ball = readVolume(ballPath);
        REQUIRE_MESSAGE(ball.ok(), (ball.ok() ? "" : ball.error()));
        CHECK(ball->dims == glm::ivec3(47));
        const Isosurface ballSurface = extractIsosurface(*ball, {iso});
        const ShellCheck ballCheck = checkShell(ballSurface.mesh);
        CHECK(ballCheck.closedOutward());
        CHECK(ballCheck.eulerCharacteristic == 2);
        CHECK(test::worstSphereDistance(ballSurface.mesh, centre, {18.0f}) < 0.5f);
        CHECK(ballCheck.volume == doctest::Approx(test::ballVolume(18.0f)).epsilon(0.03));
        CHECK(test::radialNormalFraction(ballSurface.mesh, centre, 1.0f) > 0.98f);

        const std::filesystem::path shellPath =
            write(c, grid(c, test::shellField(centre, 9.0f, 19.0f)), "shell");
        const Expected<Volume> shell = readVolume(shellPath);
        REQUIRE_MESSAGE(shell.ok(), (shell.ok() ? "" : shell.error()));
        const Isosurface shellSurface = extractIsosurface(*shell, {iso, 1, false});
        const ShellCheck shellCheck = checkShell(shellSurface.mesh);
        CHECK(shellCheck.closedOutward());
        CHECK(shellCheck.components == 2);
        CHECK(test::worstSphereDistance(shellSurface.mesh, centre, {9.0f, 19.0f}) < 0.5f);
        CHECK(shellCheck.volume ==
              doctest::Approx(test::ballVolume(19.0f) - test::ballVolume(9.0f)).epsilon(0.03));
    }
}

TEST_CASE("an anisotropic, translated, rotated NRRD lands where its header says")
{
    // Axes rotated about (1, 2, 2)/3 by 40 degrees, spacings 0.6/0.9/2.0 mm, far from the origin.
    const glm::vec3 axis = glm::normalize(glm::vec3(1, 2, 2));
    const float angle = 40.0f * std::numbers::pi_v<float> / 180.0f;
    const auto rotate = [&](glm::vec3 v) {
        return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
               axis * glm::dot(axis, v) * (1.0f - std::cos(angle));
    };
    const glm::mat3 direction(rotate({1, 0, 0}), rotate({0, 1, 0}), rotate({0, 0, 1}));
    const glm::vec3 spacing(0.6f, 0.9f, 2.0f);
    const glm::vec3 origin(120.0f, -340.0f, 55.0f);
    const glm::ivec3 dims(60, 40, 18);
    // The ball's centre is given in voxel indices and placed by hand, independent of the reader.
    const glm::vec3 index(31.5f, 19.25f, 8.6f);
    const glm::vec3 centre = origin + direction * (index * spacing);
    const float radius = 10.0f;
    const Volume v = test::sampleVolume(dims, spacing, origin, direction, test::ballField(centre, radius));
    const std::filesystem::path path = test::scratchDir("volume/world") / "rotated.nrrd";
    test::writeNrrd(path, v, {VoxelType::Int16, 100, 0});
    CHECK(test::readAll(path).find("space origin: (120,-340,55)") != std::string::npos);

    const Expected<Volume> read = readVolume(path);
    REQUIRE(read.ok());
    CHECK(read->spacing.z == doctest::Approx(2.0f));
    CHECK(glm::distance(read->direction[2], direction[2]) < 1e-5f);
    const Isosurface s = extractIsosurface(*read, {0.0f});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(check.closedOutward());
    CHECK(glm::distance(boundingBox(s.mesh).centre(), centre) < 0.5f);
    CHECK(test::worstSphereDistance(s.mesh, centre, {radius}) < 0.5f * 2.0f);
    CHECK(check.volume == doctest::Approx(test::ballVolume(radius)).epsilon(0.03));
    CHECK(test::radialNormalFraction(s.mesh, centre, 1.0f) > 0.97f);
}

TEST_CASE("a NRRD header with Windows line ends reads the same")
{
    const Volume v = test::sampleVolume(glm::ivec3(10, 9, 8), glm::vec3(1.5f), glm::vec3(5.0f),
                                        glm::mat3(1.0f), test::ballField(glm::vec3(12.0f), 4.0f));
    const std::filesystem::path dir = test::scratchDir("volume/crlf");
    test::writeNrrd(dir / "unix.nrrd", v, {VoxelType::Float32, 1, 0});
    const std::string lf = test::readAll(dir / "unix.nrrd");
    const std::size_t end = lf.find("\n\n");
    std::string windows;
    for (char c : lf.substr(0, end + 2)) {
        windows += c == '\n' ? std::string("\r\n") : std::string(1, c);
    }
    test::writeBytes(dir / "windows.nrrd", windows + lf.substr(end + 2));
    const Expected<Volume> read = readVolume(dir / "windows.nrrd");
    REQUIRE_MESSAGE(read.ok(), (read.ok() ? "" : read.error()));
    CHECK(read->values == v.values);
    CHECK(read->origin == v.origin);
    CHECK(read->spacing == v.spacing);
}

TEST_CASE("NIfTI scl_slope and scl_inter rescale the stored values")
{
    const Volume v =
        test::sampleVolume(glm::ivec3(6, 5, 4), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                           [](glm::vec3 p) { return p.x + 10.0f * p.y + 100.0f * p.z; });
    const std::filesystem::path dir = test::scratchDir("volume/nifti_slope");
    test::writeNifti(dir / "plain.nii", v, {VoxelType::Int16, 1, 0});
    std::string bytes = test::readAll(dir / "plain.nii");
    const float slope = 2.0f, intercept = -1000.0f;
    std::memcpy(bytes.data() + 112, &slope, 4);
    std::memcpy(bytes.data() + 116, &intercept, 4);
    test::writeBytes(dir / "scaled.nii", bytes);
    const Expected<Volume> read = readVolume(dir / "scaled.nii");
    REQUIRE(read.ok());
    CHECK(read->at(5, 4, 3) == doctest::Approx(2.0f * (5 + 40 + 300) - 1000.0f));
    CHECK(read->at(0, 0, 0) == doctest::Approx(-1000.0f));
}
