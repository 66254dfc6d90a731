// Shared pieces of the render tests: an OSMesa core-profile context, a smooth
// ellipsoid to draw (pixel colour classes: support/pixel_colours.h)
// and images saved under PLATEFIT_TEST_OUTPUT_DIR when a check on them fails.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"
#include "support/pixel_colours.h"

struct osmesa_context; // GL/osmesa.h's OSMesaContext points to one

namespace platefit::test {

// A current OpenGL 3.3+ core context rendering into a small dummy buffer (the
// tests draw into their own OffscreenTarget).
class OsMesaContext {
public:
    OsMesaContext();
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    bool ok() const { return m_ok; }
    const std::string& problem() const { return m_problem; }

private:
    osmesa_context* m_context = nullptr;
    std::vector<std::uint8_t> m_buffer;
    bool m_ok = false;
    std::string m_problem;
};

// An ellipsoid about the origin with the given semi-axes, as a UV sphere with
// analytic normals, counter-clockwise outward.
TriMesh ellipsoidMesh(glm::vec3 radii, int slices = 96, int stacks = 64);
// The point of the ellipsoid (semi-axes radii) in the direction of unit vector d
// from its centre, and the outward normal there.
glm::vec3 ellipsoidPoint(glm::vec3 radii, glm::vec3 d);
glm::vec3 ellipsoidNormal(glm::vec3 radii, glm::vec3 point);

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // top row first

    // Colour in [0, 1] of the pixel holding position p (pixels from the top-left).
    glm::vec3 at(glm::vec2 p) const;
    glm::vec3 atPixel(int x, int y) const;
};

bool near(glm::vec3 a, glm::vec3 b, float tolerance = 3.0f / 255.0f);

// An OSMesa context with a SceneRenderer drawing into a 4-sample offscreen
// target of `size`; fails the test when any of them cannot be made.
class SceneHarness {
public:
    // What the target holds outside the viewport rendered into.
    static constexpr glm::vec3 untouched{1, 0, 1};

    explicit SceneHarness(glm::ivec2 size);
    Image render(const SceneContent& content, const Camera& camera, glm::ivec4 viewport);
    Image render(const SceneContent& content, const Camera& camera)
    {
        return render(content, camera, {0, 0, m_size.x, m_size.y});
    }
    SceneRenderer& renderer() { return *m_renderer; }
    glm::ivec2 size() const { return m_size; }

private:
    OsMesaContext m_context;
    glm::ivec2 m_size;
    std::unique_ptr<SceneRenderer> m_renderer;
    std::optional<OffscreenTarget> m_target;
};

// Collects the outcome of checks on one image and writes it as
// PLATEFIT_TEST_OUTPUT_DIR/<name>.png if any failed.
class ImageChecks {
public:
    ImageChecks(const Image& image, std::string name) : m_image(image), m_name(std::move(name)) {}
    ~ImageChecks();
    ImageChecks(const ImageChecks&) = delete;
    ImageChecks& operator=(const ImageChecks&) = delete;

    // Records and reports (as a doctest CHECK) one condition.
    void check(bool condition, const std::string& what);

private:
    const Image& m_image;
    std::string m_name;
    bool m_failed = false;
};

} // namespace platefit::test
