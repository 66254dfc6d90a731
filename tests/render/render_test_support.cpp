// OSMesa context, test meshes and pixel checks for the render tests.
#include "render/render_test_support.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <doctest/doctest.h>

#include "render/gl_loader.h" // glad before GL/osmesa.h, which would include GL/gl.h
#include "render/png_writer.h"

#include <GL/osmesa.h>

namespace platefit::test {

OsMesaContext::OsMesaContext() : m_buffer(16 * 16 * 4)
{
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    m_context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (m_context == nullptr) {
        m_problem = "OSMesa gives no OpenGL 3.3 core context";
        return;
    }
    if (!OSMesaMakeCurrent(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
        m_problem = "OSMesa cannot make its context current";
        return;
    }
    const Status loaded = loadGl(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress));
    if (!loaded) {
        m_problem = loaded.error();
        return;
    }
    m_ok = true;
}

OsMesaContext::~OsMesaContext()
{
    if (m_context != nullptr) {
        OSMesaDestroyContext(m_context);
    }
}

glm::vec3 ellipsoidPoint(glm::vec3 radii, glm::vec3 d)
{
    const glm::vec3 scaled = d / radii;
    return d / std::sqrt(glm::dot(scaled, scaled));
}

glm::vec3 ellipsoidNormal(glm::vec3 radii, glm::vec3 point)
{
    return glm::normalize(point / (radii * radii));
}

TriMesh ellipsoidMesh(glm::vec3 radii, int slices, int stacks)
{
    constexpr float pi = 3.14159265358979f;
    TriMesh mesh;
    for (int i = 0; i <= stacks; ++i) {
        const float theta = pi * static_cast<float>(i) / static_cast<float>(stacks);
        for (int j = 0; j < slices; ++j) {
            const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
            const glm::vec3 unit{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                 std::cos(theta)};
            const glm::vec3 p = radii * unit;
            mesh.positions.push_back(p);
            mesh.normals.push_back(ellipsoidNormal(radii, p));
        }
    }
    const auto index = [slices](int i, int j) { return static_cast<unsigned>(i * slices + (j % slices)); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            // theta grows downward from +z and phi counter-clockwise about +z:
            // (i,j) (i+1,j) (i+1,j+1) is counter-clockwise seen from outside.
            if (i > 0) {
                mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
            }
            if (i + 1 < stacks) {
                mesh.triangles.push_back({index(i, j + 1), index(i + 1, j), index(i + 1, j + 1)});
            }
        }
    }
    return mesh;
}

glm::vec3 Image::atPixel(int x, int y) const
{
    const std::size_t i =
        4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return glm::vec3(rgba[i], rgba[i + 1], rgba[i + 2]) / 255.0f;
}

glm::vec3 Image::at(glm::vec2 p) const
{
    return atPixel(std::clamp(static_cast<int>(std::floor(p.x)), 0, width - 1),
                   std::clamp(static_cast<int>(std::floor(p.y)), 0, height - 1));
}

bool near(glm::vec3 a, glm::vec3 b, float tolerance)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tolerance)));
}

SceneHarness::SceneHarness(glm::ivec2 size) : m_size(size)
{
    REQUIRE_MESSAGE(m_context.ok(), m_context.problem());
    auto created = SceneRenderer::create();
    REQUIRE_MESSAGE(created.ok(), (created.ok() ? "" : created.error()));
    m_renderer = std::move(*created);
    auto made = OffscreenTarget::create(size, 4);
    REQUIRE_MESSAGE(made.ok(), (made.ok() ? "" : made.error()));
    m_target.emplace(std::move(*made));
}

Image SceneHarness::render(const SceneContent& content, const Camera& camera, glm::ivec4 viewport)
{
    m_target->bind();
    glClearColor(untouched.r, untouched.g, untouched.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    m_renderer->render(content, camera, m_size, viewport);
    return {m_size.x, m_size.y, m_target->readPixels()};
}

void ImageChecks::check(bool condition, const std::string& what)
{
    CHECK_MESSAGE(condition, (what + " (image " + m_name + ".png)"));
    m_failed = m_failed || !condition;
}

ImageChecks::~ImageChecks()
{
    if (!m_failed) {
        return;
    }
    const std::filesystem::path folder = PLATEFIT_TEST_OUTPUT_DIR;
    std::error_code ignored;
    std::filesystem::create_directories(folder, ignored);
    const Status written = writePng(folder / (m_name + ".png"), m_image.width, m_image.height, m_image.rgba);
    MESSAGE((written ? "saved " + (folder / (m_name + ".png")).string() : written.error()));
}

} // namespace platefit::test
