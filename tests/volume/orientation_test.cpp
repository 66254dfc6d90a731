// Left is left: one asymmetric phantom, defined in LPS, written in every volume
// format and frame the readers know (DICOM; NIfTI sform, qform, rotated, mirrored;
// NRRD in LPS, RAS, LAS and the spaces without anatomy; MetaImage; INR), read back
// and turned into a surface that must lie on the phantom with its left bump at +x
// and its anterior bump at -y. Each file's header is also checked by hand where
// the format's own frame is not LPS, so writer and reader cannot agree on a mistake.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <sstream>

#include "cli/cli.h"
#include "cli/cli_runner.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "planning/bone/bone.h"
#include "planning/plan/plan.h"
#include "support/test_files.h"
#include "support/volume_writers.h"
#include "volume/isosurface.h"

using namespace platefit;

namespace {

const test::Phantom phantom;

// Grid axes in LPS. A file in RAS or LAS whose own axes are its frame's x, y, z
// has these directions once in LPS; lasAxes is mirrored (determinant -1).
const glm::mat3 lpsAxes(1.0f);
const glm::mat3 rasAxes(glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1));
const glm::mat3 lasAxes(glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1));
const glm::mat3 coronalAxes(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));

// 25 degrees about (1, 2, 2) / 3: no axis of the grid is an axis of the patient.
glm::mat3 rotatedAxes()
{
    const glm::vec3 axis = glm::normalize(glm::vec3(1, 2, 2));
    const float angle = 25.0f * std::numbers::pi_v<float> / 180.0f;
    const auto rotate = [&](glm::vec3 v) {
        return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
               axis * glm::dot(axis, v) * (1.0f - std::cos(angle));
    };
    return glm::mat3(rotate({1, 0, 0}), rotate({0, 1, 0}), rotate({0, 0, 1}));
}

const glm::vec3 spacing(0.9f, 1.0f, 1.2f);

// The phantom in 0.01 mm units (so 16-bit voxels keep its shape), threshold 0.
std::function<float(glm::vec3)> field()
{
    return [](glm::vec3 p) { return 100.0f * phantom.field(p); };
}

// A grid with half-widths over 25 mm around a point near the head's centre:
// the phantom (22 mm from the centre at most) fits whichever way it is turned.
Volume phantomGrid(const glm::mat3& direction)
{
    const glm::ivec3 dims(58, 52, 44);
    const glm::vec3 middle = phantom.head.centre + glm::vec3(0.31f, -0.22f, 0.17f);
    const glm::vec3 origin = middle - direction * (0.5f * glm::vec3(dims - 1) * spacing);
    return test::sampleVolume(dims, spacing, origin, direction, field());
}

// INR keeps no origin or direction: its grid starts at 0 along LPS's axes.
Volume inrGrid()
{
    return test::sampleVolume(glm::ivec3(64, 50, 40), spacing, glm::vec3(0.0f), lpsAxes, field());
}

using Writer = std::function<std::filesystem::path(const std::filesystem::path& dir, const Volume& grid)>;

struct Case {
    const char* name;
    Volume grid;
    Writer write;
    const char* noted; // a word the orientation note must hold
    bool assumed;      // the file gives no patient frame
};

const test::Encoding int16{VoxelType::Int16, 1.0f, 0.0f};

Writer nifti(bool qform)
{
    return [qform](const std::filesystem::path& dir, const Volume& grid) {
        test::writeNifti(dir / "phantom.nii", grid, int16, false, qform);
        return dir / "phantom.nii";
    };
}

Writer nrrd(const std::string& space)
{
    return [space](const std::filesystem::path& dir, const Volume& grid) {
        test::writeNrrd(dir / "phantom.nrrd", grid, int16, false, false, space);
        return dir / "phantom.nrrd";
    };
}

std::vector<Case> cases()
{
    const auto dicom = [](const std::filesystem::path& dir, const Volume& grid) {
        test::writeDicomSeries(dir / "series", grid, "1.2.826.0.1.3680043.2.1125.12.1", 1.0f, -1024.0f);
        return dir / "series";
    };
    const auto metaImage = [](const std::string& code) -> Writer {
        return [code](const std::filesystem::path& dir, const Volume& grid) {
            test::writeMetaImage(dir / "phantom.mha", grid, int16, true, code);
            return dir / "phantom.mha";
        };
    };
    const auto inr = [](const std::filesystem::path& dir, const Volume& grid) {
        test::writeInr(dir / "phantom.inr", grid, int16);
        return dir / "phantom.inr";
    };
    return {
        {"dicom-axial", phantomGrid(lpsAxes), dicom, "DICOM", false},
        {"nifti-sform-ras", phantomGrid(lpsAxes), nifti(false), "sform", false},
        {"nifti-qform-ras", phantomGrid(lpsAxes), nifti(true), "qform", false},
        {"nifti-sform-rotated", phantomGrid(rotatedAxes()), nifti(false), "sform", false},
        {"nifti-qform-rotated", phantomGrid(rotatedAxes()), nifti(true), "qform", false},
        {"nifti-sform-mirrored", phantomGrid(lasAxes), nifti(false), "sform", false},
        {"nifti-qform-mirrored", phantomGrid(lasAxes), nifti(true), "qform", false},
        {"nrrd-lps", phantomGrid(lpsAxes), nrrd("left-posterior-superior"), "(LPS)", false},
        {"nrrd-ras", phantomGrid(rasAxes), nrrd("right-anterior-superior"), "(RAS)", false},
        {"nrrd-las", phantomGrid(lasAxes), nrrd("left-anterior-superior"), "(LAS)", false},
        {"nrrd-ras-short-rotated", phantomGrid(rotatedAxes()), nrrd("RAS"), "(RAS)", false},
        {"nrrd-scanner-xyz", phantomGrid(lpsAxes), nrrd("scanner-xyz"), "scanner-xyz", true},
        {"nrrd-3d-right-handed", phantomGrid(lpsAxes), nrrd("3D-right-handed"), "3D-right-handed", true},
        {"nrrd-no-space", phantomGrid(lpsAxes), nrrd(""), "no space", true},
        {"metaimage-coronal", phantomGrid(coronalAxes), metaImage("RSA"), "MetaImage", false},
        {"metaimage-rotated", phantomGrid(rotatedAxes()), metaImage(""), "MetaImage", false},
        {"inr", inrGrid(), inr, "INR", true},
    };
}

// The numbers on the header line that starts with key, brackets and commas aside.
std::vector<float> numbersAfter(const std::string& text, const std::string& key)
{
    const std::size_t at = text.find("\n" + key);
    std::string line = text.substr(at + 1 + key.size(), text.find('\n', at + 1) - at - 1 - key.size());
    for (char& ch : line) {
        ch = ch == '(' || ch == ')' || ch == ',' ? ' ' : ch;
    }
    std::istringstream in(line);
    std::vector<float> numbers;
    for (float v; in >> v;) {
        numbers.push_back(v);
    }
    return numbers;
}

// The vertex farthest along a direction.
glm::vec3 extreme(const TriMesh& mesh, glm::vec3 along)
{
    glm::vec3 best = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        best = glm::dot(p, along) > glm::dot(best, along) ? p : best;
    }
    return best;
}

// Where a surface of the phantom must be, from the phantom alone.
void checkPhantomSurface(const TriMesh& mesh, float halfVoxel)
{
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 1);
    CHECK(shell.eulerCharacteristic == 2);
    REQUIRE_FALSE(mesh.positions.empty());
    float worst = 0.0f;
    std::size_t alongNormal = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        worst = std::max(worst, phantom.distance(mesh.positions[v]));
        alongNormal += glm::dot(mesh.normals[v], phantom.normal(mesh.positions[v])) > 0.9f ? 1 : 0;
    }
    CHECK(worst < halfVoxel);
    CHECK(double(alongNormal) > 0.95 * double(mesh.positions.size()));
    // The left bump's tip is the leftmost point (+x), the anterior bump's the most anterior (-y);
    // the right and the back are the plain ball's.
    const glm::vec3 c = phantom.head.centre;
    CHECK(glm::distance(extreme(mesh, {1, 0, 0}), c + glm::vec3(22, 0, 0)) < 1.0f);
    CHECK(glm::distance(extreme(mesh, {0, -1, 0}), c + glm::vec3(0, -20, 0)) < 1.0f);
    CHECK(extreme(mesh, {-1, 0, 0}).x == doctest::Approx(c.x - 16.0f).epsilon(0.02));
    CHECK(extreme(mesh, {0, 1, 0}).y == doctest::Approx(c.y + 16.0f).epsilon(0.02));
}

} // namespace

TEST_CASE("the asymmetric phantom comes out in LPS from every format and frame")
{
    for (const Case& c : cases()) {
        const std::string name = c.name;
        CAPTURE(name);
        const std::filesystem::path path = c.write(test::scratchDir("volume/orientation/" + name), c.grid);
        const Expected<Volume> volume = readVolume(path);
        REQUIRE_MESSAGE(volume.ok(), (volume.ok() ? "" : volume.error()));
        REQUIRE(volume->notes.size() == 1);
        const std::string note = volume->notes.front();
        CAPTURE(note);
        CHECK(note.starts_with("orientation: "));
        CHECK(note.find(c.noted) != std::string::npos);
        CHECK(volume->orientationAssumed == c.assumed);
        CHECK(volume->warnings.empty());
        // The reader's frame is the grid's, in LPS (INR's grid starts at 0, as INR's always
        // does); the mirrored grids (lasAxes) keep their negative determinant, so the
        // isosurface has to turn its triangles to stay outward.
        for (const glm::vec3 corner : {glm::vec3(0), glm::vec3(c.grid.dims - 1), glm::vec3(7, 0, 3)}) {
            CHECK(glm::distance(volume->toWorld(corner), c.grid.toWorld(corner)) < 1e-3f);
        }
        const Isosurface surface = extractIsosurface(*volume, {0.0f});
        checkPhantomSurface(surface.mesh, 0.5f * 1.2f);
    }
}

TEST_CASE("files in RAS and LAS hold the numbers of their own frame")
{
    // The phantom's grid along LPS, written as NIfTI: the sform is RAS, so its i and
    // j columns point to -x and -y (the issue's diag(-vx, -vy, vz)), and the origin flips too.
    const Volume grid = phantomGrid(lpsAxes);
    const std::filesystem::path dir = test::scratchDir("volume/orientation/headers");
    test::writeNifti(dir / "lps_grid.nii", grid, int16);
    const std::string nii = test::readAll(dir / "lps_grid.nii");
    const auto f32 = [&](std::size_t offset) {
        float v;
        std::memcpy(&v, nii.data() + offset, 4);
        return v;
    };
    CHECK(f32(280) == doctest::Approx(-0.9f)); // srow_x[0]
    CHECK(f32(280 + 16 + 4) == doctest::Approx(-1.0f));
    CHECK(f32(280 + 32 + 8) == doctest::Approx(1.2f));
    CHECK(f32(280 + 12) == doctest::Approx(-grid.origin.x));
    CHECK(f32(280 + 16 + 12) == doctest::Approx(-grid.origin.y));
    CHECK(f32(280 + 32 + 12) == doctest::Approx(grid.origin.z));

    // Grids along right, anterior, superior and along left, anterior, superior are
    // plain in RAS and in LAS: their space directions are the spacings on the diagonal.
    test::writeNrrd(dir / "ras.nrrd", phantomGrid(rasAxes), int16, false, false, "right-anterior-superior");
    test::writeNrrd(dir / "las.nrrd", phantomGrid(lasAxes), int16, false, false, "left-anterior-superior");
    for (const char* file : {"ras.nrrd", "las.nrrd"}) {
        CAPTURE(file);
        const std::vector<float> d = numbersAfter(test::readAll(dir / file), "space directions:");
        REQUIRE(d.size() == 9);
        for (int i = 0; i < 9; ++i) {
            CHECK(d[std::size_t(i)] == doctest::Approx(i % 4 == 0 ? spacing[i / 4] : 0.0f));
        }
    }
}

TEST_CASE("a surface file is LPS unless declared RAS; a RAS one is mirrored in x and y to LPS")
{
    const std::filesystem::path dir = test::scratchDir("volume/orientation/surfaces");
    const TriMesh lps = extractIsosurface(phantomGrid(lpsAxes), {0.0f}).mesh;
    TriMesh ras = lps; // the same patient in RAS numbers: x and y negated
    for (glm::vec3& p : ras.positions) {
        p = {-p.x, -p.y, p.z};
    }
    REQUIRE(writeStl(dir / "lps.stl", lps).ok());
    REQUIRE(writeStl(dir / "ras.stl", ras).ok());

    const Expected<Bone> asLps = loadBone({dir / "lps.stl"});
    REQUIRE(asLps.ok());
    checkPhantomSurface(asLps->mesh(), 0.5f * 1.2f);
    CHECK(asLps->report.notes.empty());

    SurfaceSource declared{dir / "ras.stl"};
    declared.space = SurfaceSpace::Ras;
    const Expected<Bone> fromRas = loadBone(declared);
    REQUIRE(fromRas.ok());
    checkPhantomSurface(fromRas->mesh(), 0.5f * 1.2f);
    CHECK(fromRas->source.space == SurfaceSpace::Ras); // a plan on it records the frame
    REQUIRE(fromRas->report.notes.size() == 1);
    CHECK(fromRas->report.notes[0].find("RAS") != std::string::npos);

    // Undeclared, the RAS file's left bump is on the patient's right: the check above would fail.
    const Expected<Bone> undeclared = loadBone({dir / "ras.stl"});
    REQUIRE(undeclared.ok());
    CHECK(extreme(undeclared->mesh(), {-1, 0, 0}).x < -phantom.head.centre.x - 20.0f);

    // A CT volume says its own orientation: a RAS declaration is ignored, with a warning.
    test::writeNrrd(dir / "phantom.nrrd", phantomGrid(rasAxes), int16, false, false,
                    "right-anterior-superior");
    SurfaceSource volume{dir / "phantom.nrrd", 1.0f, 0.0f};
    volume.space = SurfaceSpace::Ras;
    const Expected<Bone> ct = loadBone(volume);
    REQUIRE(ct.ok());
    checkPhantomSurface(ct->mesh(), 0.5f * 1.2f);
    CHECK(ct->report.notes.size() == 1); // "NRRD space right-anterior-superior (RAS), converted to LPS"
    REQUIRE(ct->report.warnings.size() == 1);
    CHECK(ct->report.warnings[0].find("RAS declaration is ignored") != std::string::npos);
}

TEST_CASE("the CLI's --ras mirrors a surface file, and a plan records its frame")
{
    const std::filesystem::path dir = test::scratchDir("volume/orientation/cli_ras");
    TriMesh ras = extractIsosurface(phantomGrid(lpsAxes), {0.0f}).mesh;
    for (glm::vec3& p : ras.positions) {
        p = {-p.x, -p.y, p.z};
    }
    REQUIRE(writeStl(dir / "ras.stl", ras).ok());
    // The left bump's tip in LPS: only there when the file is mirrored back.
    const glm::vec3 tip = phantom.head.centre + glm::vec3(22, 0, 0);
    const std::string at = std::to_string(tip.x) + "," + std::to_string(tip.y) + "," + std::to_string(tip.z);
    const auto plan = dir / "plan.json";
    const auto placed = test::runPlatefit({"place", "--mesh", (dir / "ras.stl").string(), "--ras", "--plate",
                                           "M-4138", "--center", at, "--save-plan", plan.string()});
    REQUIRE_MESSAGE(placed.code == ExitOk, placed.err);
    CHECK(placed.err.find("note: orientation: declared RAS") != std::string::npos);
    const Expected<Plan> saved = loadPlan(plan);
    REQUIRE(saved.ok());
    CHECK(saved->meshSpace == SurfaceSpace::Ras);
    REQUIRE(saved->plates.size() == 1);
    CHECK(glm::distance(saved->plates[0].centre, tip) < 1.0f);
    CHECK(test::readAll(plan).find(R"("space": "RAS")") != std::string::npos);
    // Exported from the plan, the plate lands on the mirrored surface again.
    const auto exported =
        test::runPlatefit({"export", "--plan", plan.string(), "--out", (dir / "p.stl").string()});
    REQUIRE_MESSAGE(exported.code == ExitOk, exported.err);
    const Expected<TriMesh> plate = readStl(dir / "p.stl");
    REQUIRE(plate.ok());
    CHECK(glm::distance(boundingBox(*plate).centre(), tip) < 4.0f);

    // Without --ras the bump is not there: the centre is far from any surface.
    const auto undeclared = test::runPlatefit(
        {"place", "--mesh", (dir / "ras.stl").string(), "--plate", "M-4138", "--center", at});
    CHECK(undeclared.code == ExitPlacementFailed);
}

TEST_CASE("a plan saved before volumes were read in LPS is moved into LPS once, with a warning")
{
    const std::filesystem::path dir = test::scratchDir("volume/orientation/old_plan");
    test::writeNrrd(dir / "phantom.nrrd", phantomGrid(rasAxes), int16, false, false,
                    "right-anterior-superior");
    // The left bump's tip where platefit used to put it: in the file's own RAS numbers.
    const glm::vec3 tip = phantom.head.centre + glm::vec3(22, 0, 0);
    const glm::vec3 tipInRas(-tip.x, -tip.y, tip.z);
    const auto planText = [&](const std::string& extra) {
        return R"({"version": 1, "mesh": {"path": "phantom.nrrd", "iso": 0)" + extra +
               R"(}, "plates": [{"article": "M-4138", "center": [)" + std::to_string(tipInRas.x) + ", " +
               std::to_string(tipInRas.y) + ", " + std::to_string(tipInRas.z) +
               R"(], "direction": [0, 0, 1], "kept": true}]})";
    };
    test::writeBytes(dir / "old.json", planText(""));
    const auto exported = test::runPlatefit(
        {"export", "--plan", (dir / "old.json").string(), "--out", (dir / "old.stl").string()});
    REQUIRE_MESSAGE(exported.code == ExitOk, exported.err);
    CHECK(exported.err.find("its plates were moved from the file's frame into LPS") != std::string::npos);
    const Expected<TriMesh> plate = readStl(dir / "old.stl");
    REQUIRE(plate.ok());
    CHECK(glm::distance(boundingBox(*plate).centre(), tip) < 4.0f); // on the left bump, where it was planned

    // A plan that records its frame is taken as it is: there, those numbers are off the bone.
    test::writeBytes(dir / "new.json", planText(R"(, "space": "LPS")"));
    const auto taken = test::runPlatefit(
        {"export", "--plan", (dir / "new.json").string(), "--out", (dir / "new.stl").string()});
    CHECK(taken.code == ExitPlacementFailed);
    CHECK(taken.err.find("moved") == std::string::npos);
}
