// What the readers say when a file's orientation cannot be trusted: a NRRD
// space they cannot place in LPS is refused with the file and the space named,
// and a MetaImage whose AnatomicalOrientation disagrees with its TransformMatrix
// is read by the matrix with a warning that says so. (That each format says how
// it was placed in LPS is checked with the phantom in orientation_test.cpp.)
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "support/test_files.h"
#include "support/volume_writers.h"

using namespace platefit;

namespace {

// A small ball whose centre is off the grid's middle toward +x (the patient's left);
// read mirrored, it would be 12 mm away from where it belongs.
Volume offCentreBall(const glm::mat3& direction)
{
    const glm::ivec3 dims(21, 17, 13);
    const glm::vec3 centre(6.0f, 0.0f, 0.0f);
    const glm::vec3 origin = -direction * (0.5f * glm::vec3(dims - 1));
    return test::sampleVolume(dims, glm::vec3(1.0f), origin, direction, test::ballField(centre, 3.0f));
}

// The world position of the largest voxel value: where the ball's centre was read.
glm::vec3 brightest(const Volume& v)
{
    glm::vec3 best(0.0f);
    float value = -1e30f;
    for (int k = 0; k < v.dims.z; ++k) {
        for (int j = 0; j < v.dims.y; ++j) {
            for (int i = 0; i < v.dims.x; ++i) {
                if (v.at(i, j, k) > value) {
                    value = v.at(i, j, k);
                    best = v.toWorld(glm::vec3(i, j, k));
                }
            }
        }
    }
    return best;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

TEST_CASE("a NRRD space that cannot be placed in LPS is refused, naming the file and the space")
{
    const std::filesystem::path dir = test::scratchDir("volume/orientation_refusals/nrrd");
    struct Refused {
        const char* space;
        const char* why; // a word of the reason
    };
    for (const Refused r :
         {Refused{"patient-xyz", "not a 3D space"}, Refused{"3D-left-handed", "mirror"},
          Refused{"right-anterior-superior-time", "not a 3D space"}, Refused{"LPST", "not a 3D space"}}) {
        const std::string space = r.space;
        CAPTURE(space);
        const std::filesystem::path path = dir / (space + ".nrrd");
        test::writeNrrd(path, offCentreBall(glm::mat3(1.0f)), {}, false, false, space);
        const Expected<Volume> read = readVolume(path);
        REQUIRE_FALSE(read.ok());
        CHECK(read.error().starts_with("cannot read '" + path.string() + "': "));
        CHECK(has(read.error(), "NRRD space '" + space + "'"));
        CHECK(has(read.error(), r.why));
        // It lists what it does read.
        CHECK(has(read.error(), "right-anterior-superior (RAS)"));
    }
}

TEST_CASE("NRRD space names are read in any case")
{
    const std::filesystem::path dir = test::scratchDir("volume/orientation_refusals/case");
    test::writeNrrd(dir / "ras.nrrd", offCentreBall(glm::mat3(1.0f)), {}, false, false,
                    "Right-Anterior-Superior");
    const Expected<Volume> read = readVolume(dir / "ras.nrrd");
    REQUIRE(read.ok());
    // The writer put the ball at +x of LPS; RAS numbers read as such land it there again.
    CHECK(glm::distance(brightest(*read), glm::vec3(6, 0, 0)) < 1.0f);
}

TEST_CASE("a MetaImage AnatomicalOrientation that disagrees with its TransformMatrix gives a warning")
{
    const std::filesystem::path dir = test::scratchDir("volume/orientation_refusals/metaimage");
    const float quarter = std::numbers::pi_v<float> / 4.0f;
    const glm::mat3 diagonal(glm::vec3(std::cos(quarter), std::sin(quarter), 0),
                             glm::vec3(-std::sin(quarter), std::cos(quarter), 0), glm::vec3(0, 0, 1));
    const glm::mat3 coronal(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    struct Code {
        glm::mat3 direction;
        const char* code;
        std::vector<std::string> warned; // words of the warning; none when it agrees
    };
    const Code codes[] = {
        // ITK's letters name the side each axis comes from: +x, +y, +z of LPS are R, A, I.
        {glm::mat3(1.0f), "RAI", {}},
        {glm::mat3(1.0f), "rai", {}},
        {glm::mat3(1.0f), "???", {}},
        {coronal, "RSA", {}},
        // An axis at 45 degrees between +x and +y fits R or A.
        {diagonal, "RAI", {}},
        {diagonal, "ALI", {}},
        {glm::mat3(1.0f), "LPS", {"AnatomicalOrientation LPS", "makes it RAI", "point to"}},
        {glm::mat3(1.0f), "RAS", {"AnatomicalOrientation RAS", "makes it RAI"}},
        {coronal, "RAI", {"makes it RSA"}},
        {glm::mat3(1.0f), "XYZ", {"'XYZ'", "R/L, A/P, I/S"}},
    };
    int n = 0;
    for (const Code& c : codes) {
        const std::string code = c.code;
        CAPTURE(code);
        const std::filesystem::path path = dir / ("v" + std::to_string(n++) + ".mha");
        test::writeMetaImage(path, offCentreBall(c.direction), {VoxelType::Float32, 1, 0}, false, code);
        const Expected<Volume> read = readVolume(path);
        REQUIRE(read.ok());
        // Whatever the code says, the TransformMatrix places the ball: at +x.
        CHECK(glm::distance(brightest(*read), glm::vec3(6, 0, 0)) < 1.0f);
        if (c.warned.empty()) {
            CHECK(read->warnings.empty());
            continue;
        }
        REQUIRE(read->warnings.size() == 1);
        const std::string warning = read->warnings.front();
        CAPTURE(warning);
        CHECK(has(warning, "the TransformMatrix was used"));
        for (const std::string& word : c.warned) {
            CHECK(has(warning, word));
        }
    }
}
