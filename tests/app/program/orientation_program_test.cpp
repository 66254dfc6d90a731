// Left is left, in the whole program: one asymmetric phantom (a head with a
// bump on the patient's left and one anterior, defined in LPS) written in every
// format platefit opens, each opened by the viewer under a virtual display. In
// the coronal view (the patient faces the viewer) the left bump must be on the
// image's right; in the axial view (from superior, anterior up) the anterior
// bump must be at the image's top. A RAS surface opened without --ras is the
// control: its bump lands on the wrong side.
#include <doctest/doctest.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <stb_image.h>

#include "mesh/mesh_io.h"
#include "support/pixel_colours.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"
#include "support/volume_writers.h"
#include "viewer_layout.h"
#include "volume/isosurface.h"

namespace platefit {
namespace {

constexpr int width = 720;
constexpr int height = 560;
const test::Phantom phantom;

// The view's ivory silhouette: its extreme rows and columns, and where the
// plain sphere's extremes lie (the bumps leave the head's other sides as they are).
struct Silhouette {
    int top = height, bottom = -1, left = width, right = -1;
    int topColumn = 0; // middle of the topmost row's run: the head's centre column in a coronal view
    int leftRow = 0;   // middle of the leftmost column's run: the head's centre row in an axial view
    bool found() const { return bottom >= 0; }
};

Silhouette silhouetteOf(const std::filesystem::path& png)
{
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load(png.string().c_str(), &w, &h, &channels, 3);
    REQUIRE(pixels != nullptr);
    REQUIRE(w == width);
    Silhouette s;
    int topFirst = -1, topLast = -1, leftFirst = -1, leftLast = -1;
    const int viewBottom = h - test::statusHeight;
    for (int y = 0; y < viewBottom; ++y) {
        for (int x = test::panelWidth + 1; x < w; ++x) {
            const unsigned char* p = pixels + 3 * (y * w + x);
            const bool inset = x >= w - test::insetCorner && y >= viewBottom - test::insetCorner;
            if (inset || !test::isIvory(glm::vec3(p[0], p[1], p[2]) / 255.0f)) {
                continue;
            }
            if (y < s.top) {
                s.top = y;
                topFirst = x;
            }
            if (y == s.top) {
                topLast = x;
            }
            if (x < s.left) {
                s.left = x;
                leftFirst = leftLast = y;
            } else if (x == s.left) {
                leftLast = y;
            }
            s.right = std::max(s.right, x);
            s.bottom = std::max(s.bottom, y);
        }
    }
    stbi_image_free(pixels);
    s.topColumn = (topFirst + topLast) / 2;
    s.leftRow = (leftFirst + leftLast) / 2;
    return s;
}

// The viewer's screenshot of a file in a standard view.
Silhouette viewed(const std::filesystem::path& file, const std::string& view, const std::string& extra)
{
    const auto png = file.parent_path() / (file.filename().string() + "_" + view + ".png");
    const std::string command = std::string(PLATEFIT_XVFB_RUN) + " -a -s '-screen 0 1280x1024x24' '" +
                                PLATEFIT_VIEWER + "' '" + file.string() + "' " + extra + " --view " + view +
                                " --samples 0 --frames 3 --size " + std::to_string(width) + "x" +
                                std::to_string(height) + " --screenshot '" + png.string() + "' 2>/dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    return silhouetteOf(png);
}

// How far the image's right side reaches past its left, from the head's centre,
// in units of the head's radius (the left bump adds 6 mm to a 16 mm head: +0.375).
float rightOverLeft(const Silhouette& coronal)
{
    const float radius =
        0.5f * float(coronal.bottom - coronal.top); // the bumps stay within the head's height
    return (float(coronal.right - coronal.topColumn) - float(coronal.topColumn - coronal.left)) / radius;
}

// How far the image's top reaches past its bottom, from the head's centre row,
// in head radii (the anterior bump adds 4 mm: +0.25).
float topOverBottom(const Silhouette& axial)
{
    const float radius = (float(axial.right - axial.left) / (16.0f + 22.0f)) * 16.0f;
    return (float(axial.leftRow - axial.top) - float(axial.bottom - axial.leftRow)) / radius;
}

const test::Encoding hundredths{VoxelType::Int16, 100.0f, 0.0f};

// A grid of 1 mm voxels around the phantom with the given axes (in LPS).
Volume phantomGrid(const glm::mat3& axes)
{
    const glm::ivec3 dims(56, 56, 56);
    const glm::vec3 middle = phantom.head.centre + glm::vec3(3.0f, -2.0f, 0.0f);
    const glm::vec3 origin = middle - axes * (0.5f * glm::vec3(dims - 1));
    return test::sampleVolume(dims, glm::vec3(1.0f), origin, axes,
                              [](glm::vec3 p) { return phantom.field(p); });
}

struct Format {
    const char* name;
    std::function<std::filesystem::path(const std::filesystem::path& dir)> write;
    const char* extra; // viewer options besides the view
};

std::vector<Format> formats()
{
    const glm::mat3 lps(1.0f);
    const glm::mat3 ras(glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1));
    const glm::mat3 las(glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1));
    const glm::mat3 coronal(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    const auto nrrd = [](glm::mat3 axes, std::string space) {
        return [axes, space](const std::filesystem::path& dir) {
            test::writeNrrd(dir / "phantom.nrrd", phantomGrid(axes), hundredths, false, false, space);
            return dir / "phantom.nrrd";
        };
    };
    const auto nifti = [](glm::mat3 axes, bool qform) {
        return [axes, qform](const std::filesystem::path& dir) {
            test::writeNifti(dir / "phantom.nii", phantomGrid(axes), hundredths, false, qform);
            return dir / "phantom.nii";
        };
    };
    // The phantom's surface as STL: in LPS, or mirrored in x and y (RAS).
    const auto stl = [](bool ras) {
        return [ras](const std::filesystem::path& dir) {
            TriMesh mesh = extractIsosurface(phantomGrid(glm::mat3(1.0f)), {0.0f, 1, true}).mesh;
            for (glm::vec3& p : mesh.positions) {
                p = ras ? glm::vec3(-p.x, -p.y, p.z) : p;
            }
            const auto path = dir / "phantom.stl";
            REQUIRE(writeStl(path, mesh).ok());
            return path;
        };
    };
    return {
        {"dicom",
         [lps](const std::filesystem::path& dir) {
             test::writeDicomSeries(dir / "series", phantomGrid(lps), "1.2.826.0.1.3680043.2.1125.12.7",
                                    0.01f, 0.0f);
             return dir / "series";
         },
         "--iso 0"},
        {"nifti-sform", nifti(lps, false), "--iso 0"},
        {"nifti-qform", nifti(lps, true), "--iso 0"},
        {"nifti-mirrored", nifti(las, false), "--iso 0"},
        {"nrrd-lps", nrrd(lps, "left-posterior-superior"), "--iso 0"},
        {"nrrd-ras", nrrd(ras, "right-anterior-superior"), "--iso 0"},
        {"nrrd-las", nrrd(las, "left-anterior-superior"), "--iso 0"},
        {"metaimage",
         [coronal](const std::filesystem::path& dir) {
             test::writeMetaImage(dir / "phantom.mha", phantomGrid(coronal), hundredths, false);
             return dir / "phantom.mha";
         },
         "--iso 0"},
        {"inr",
         [lps](const std::filesystem::path& dir) {
             // INR keeps no origin: the grid starts at 0 along LPS's axes.
             test::writeInr(dir / "phantom.inr",
                            test::sampleVolume(glm::ivec3(64), glm::vec3(1.0f), glm::vec3(0.0f), lps,
                                               [](glm::vec3 p) { return phantom.field(p); }),
                            hundredths);
             return dir / "phantom.inr";
         },
         "--iso 0"},
        {"stl-lps", stl(false), ""},
        {"stl-ras", stl(true), "--ras"},
    };
}

} // namespace

TEST_CASE("every format opens with the patient's left on the image's right in the coronal view")
{
    for (const Format& format : formats()) {
        INFO(std::string(format.name));
        const auto dir = test::scratchDir(std::string("viewer_orientation/") + format.name);
        const auto file = format.write(dir);
        const Silhouette coronal = viewed(file, "coronal", format.extra);
        REQUIRE(coronal.found());
        CHECK(rightOverLeft(coronal) > 0.25f);
        const Silhouette axial = viewed(file, "axial", format.extra);
        REQUIRE(axial.found());
        CHECK(topOverBottom(axial) > 0.15f);
    }
}

TEST_CASE("a RAS surface opened as LPS shows its left bump on the wrong side: the checks can fail")
{
    const auto dir = test::scratchDir("viewer_orientation/stl-ras-undeclared");
    const Format ras = formats().back();
    const auto file = ras.write(dir);
    const Silhouette coronal = viewed(file, "coronal", "");
    REQUIRE(coronal.found());
    CHECK(rightOverLeft(coronal) < -0.25f);
    const Silhouette axial = viewed(file, "axial", "");
    REQUIRE(axial.found());
    CHECK(topOverBottom(axial) < -0.15f);
}

} // namespace platefit
