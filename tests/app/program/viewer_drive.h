// What the X-event tests share: whether they can run, how a drive_*.sh script
// is run under a fresh virtual display, window pixels as the scripts take them,
// and a box whose pixels in the viewer's coronal view are known.
#pragma once

#include <filesystem>
#include <string>

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"
#include "render/camera.h"
#include "viewer_layout.h"

namespace platefit::test {

// The window the scripts open (--size).
constexpr int driveWidth = 1000;
constexpr int driveHeight = 700;
constexpr float wheelStepDegrees = 5.0f; // the viewer's default Wheel step

// False (with a message) when xdotool or Xvfb is missing.
bool canDriveX();

// Runs tests/app/program/SCRIPT VIEWER ARGUMENTS under a fresh virtual display; its exit status.
int drive(const std::string& script, const std::string& arguments);

std::string quoted(const std::filesystem::path& path);

// The scripts' window size as --size takes it: "1000x700".
std::string driveSize();

// The angle between two directions, in degrees.
float degreesBetween(glm::vec3 a, glm::vec3 b);

// A file's whole text (a saved plan, to compare byte for byte).
std::string fileText(const std::filesystem::path& path);

// A window pixel as the scripts take it: "x y".
std::string pixelArguments(glm::ivec2 p);

// The window pixel showing p, for the camera the viewer sets up for its 3D view.
glm::ivec2 windowPixel(const Camera& camera, glm::vec3 p);

// An 80 x 40 x 60 mm box saved as folder/box.stl, and where the viewer's
// coronal view shows a point of it: the camera the viewer sets up for its view
// rectangle. The front face (y = -20) faces that camera.
struct CoronalBox {
    std::filesystem::path file;
    TriMesh mesh;
    Camera camera;

    explicit CoronalBox(const std::filesystem::path& folder);
    static glm::ivec2 view() { return {driveWidth - panelWidth, driveHeight - statusHeight}; }
    // The window pixel showing p.
    glm::ivec2 pixel(glm::vec3 p) const;
};

} // namespace platefit::test
