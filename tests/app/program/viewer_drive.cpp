// What the X-event tests share (see viewer_drive.h).
#include "viewer_drive.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/file_io.h"
#include "mesh/mesh_io.h"
#include "support/synthetic_surfaces.h"

namespace platefit::test {

bool canDriveX()
{
    if (std::string(PLATEFIT_XDOTOOL).empty() || std::string(PLATEFIT_XVFB).empty()) {
        MESSAGE("skipped: xdotool or Xvfb is not installed (Debian packages xdotool, xvfb)");
        return false;
    }
    return true;
}

int drive(const std::string& script, const std::string& arguments)
{
    std::string command = "timeout 60 '" + std::string(PLATEFIT_XVFB_RUN) +
                          "' -a -s '-screen 0 1280x900x24' bash '" + PLATEFIT_SOURCE_DIR +
                          "/tests/app/program/" + script + "' '" + PLATEFIT_VIEWER + "' " + arguments;
    return std::system(command.c_str());
}

std::string quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::string driveSize() { return std::to_string(driveWidth) + "x" + std::to_string(driveHeight); }

float degreesBetween(glm::vec3 a, glm::vec3 b)
{
    float cosine = glm::dot(glm::normalize(a), glm::normalize(b));
    return glm::degrees(std::acos(std::clamp(cosine, -1.0f, 1.0f)));
}

CoronalBox::CoronalBox(const std::filesystem::path& folder)
    : file(folder / "box.stl"), mesh(gridBoxMesh({-40.0f, -20.0f, -30.0f}, {40.0f, 20.0f, 30.0f}, 2.0f))
{
    REQUIRE(writeStl(file, mesh).ok());
    camera.setPreset(ViewPreset::Coronal);
    camera.frame(boundingBox(mesh), static_cast<float>(view().x) / static_cast<float>(view().y));
}

std::string fileText(const std::filesystem::path& path)
{
    auto bytes = readWholeFile(path);
    REQUIRE(bytes.ok());
    return *bytes;
}

std::string pixelArguments(glm::ivec2 p) { return std::to_string(p.x) + " " + std::to_string(p.y); }

glm::ivec2 windowPixel(const Camera& camera, glm::vec3 p)
{
    glm::vec3 projected = camera.project(p, CoronalBox::view());
    return {panelWidth + static_cast<int>(std::lround(projected.x)),
            static_cast<int>(std::lround(projected.y))};
}

glm::ivec2 CoronalBox::pixel(glm::vec3 p) const { return windowPixel(camera, p); }

} // namespace platefit::test
