// Draws the scene: bone and plates with headlight shading (a plate in gold or
// by its gap; the selected fragment drawn again over the bone, tinted), the
// guides, the translucent mirror and the handle's rings, markers and the centre
// as sprites lifted over the bone, then the orientation inset.
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "render/detail/orientation_inset.h"
#include "render/detail/scene_materials.h"
#include "render/detail/scene_programs.h"

namespace platefit {

namespace {

Material plateMaterial(const SceneStyle& style, PlateLook look)
{
    switch (look) {
    case PlateLook::Current: return {style.plateCurrent, 0.35f, 0.55f, 40.0f, 0.8f, {}, {}};
    case PlateLook::Kept: return {style.plateKept, 0.35f, 0.30f, 40.0f, 0.8f, {}, {}};
    case PlateLook::Selected:
        return {style.plateKept, 0.35f, 0.30f, 40.0f, 0.8f, style.plateSelectedGlow, {0.9f, 0.8f, 0.4f}};
    }
    return {};
}

void applyGapColours(const ShaderProgram& program, const SceneStyle& style, const PlateDrawItem& plate)
{
    const bool byGap = plate.gap && plate.mesh->hasGaps();
    program.set("uGapMode", byGap ? 1 : 0);
    if (!byGap) {
        return;
    }
    const float shade = plate.look == PlateLook::Current ? 1.0f : style.keptShade;
    program.set("uGapRedAt", std::max(plate.gap->redAtMm, 1e-3f));
    program.set("uGapTouch", shade * style.gapTouch);
    program.set("uGapFar", shade * style.gapFar);
    program.set("uGapNotMeasured", shade * style.gapNotMeasured);
}

// Markers a baseline samples every millimetre merge into a blob that hides the
// plate when zoomed out: no wider than their typical spacing on screen.
float crowdedDiameter(const std::vector<glm::vec3>& markers, const Camera& camera, glm::ivec2 viewSize,
                      float diameter)
{
    if (markers.size() < 2) {
        return diameter;
    }
    std::vector<float> spacing;
    spacing.reserve(markers.size() - 1);
    glm::vec2 previous{camera.project(markers.front(), viewSize)};
    for (std::size_t i = 1; i < markers.size(); ++i) {
        const glm::vec2 next{camera.project(markers[i], viewSize)};
        spacing.push_back(glm::length(next - previous));
        previous = next;
    }
    std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
    return std::clamp(spacing[spacing.size() / 2], std::min(4.0f, diameter), diameter);
}

} // namespace

Expected<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const SceneStyle& style)
{
    auto mesh = ShaderProgram::fromEmbedded("mesh.vert", "mesh.frag");
    if (!mesh) {
        return fail(mesh.error());
    }
    auto marker = ShaderProgram::fromEmbedded("marker.vert", "marker.frag");
    if (!marker) {
        return fail(marker.error());
    }
    auto overlay = ShaderProgram::fromEmbedded("overlay.vert", "overlay.frag");
    if (!overlay) {
        return fail(overlay.error());
    }
    auto guide = ShaderProgram::fromEmbedded("guide.vert", "overlay.frag");
    if (!guide) {
        return fail(guide.error());
    }
    auto programs = std::unique_ptr<Programs>(
        new Programs{std::move(*mesh), std::move(*marker), std::move(*overlay), std::move(*guide)});
    return std::unique_ptr<SceneRenderer>(new SceneRenderer(style, std::move(programs)));
}

SceneRenderer::SceneRenderer(const SceneStyle& style, std::unique_ptr<Programs> programs)
    : m_style(style), m_programs(std::move(programs))
{
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::render(const SceneContent& content, const Camera& camera, glm::ivec2 framebufferSize,
                           glm::ivec4 viewport)
{
    if (viewport.z <= 0 || viewport.w <= 0) {
        return;
    }
    // GL counts rows from the bottom; the UI (and the viewport given) from the top.
    const int bottom = framebufferSize.y - (viewport.y + viewport.w);
    glViewport(viewport.x, bottom, viewport.z, viewport.w);
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x, bottom, viewport.z, viewport.w);
    glClearColor(m_style.background.r, m_style.background.g, m_style.background.b, 1.0f);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glCullFace(GL_BACK);
    glDisable(GL_BLEND);

    const glm::ivec2 viewSize{viewport.z, viewport.w};
    const glm::mat4 view = camera.view();
    const glm::mat4 projection =
        camera.projection(static_cast<float>(viewSize.x) / static_cast<float>(viewSize.y));

    const ShaderProgram& mesh = m_programs->mesh;
    mesh.use();
    mesh.set("uView", view);
    mesh.set("uProjection", projection);
    mesh.set("uGapMode", 0);
    mesh.set("uOpacity", 1.0f);
    if (content.bone != nullptr) {
        applyMaterial(mesh, boneMaterial(m_style));
        drawMesh(*content.bone);
    }
    if (content.selectedFragment != nullptr) {
        // The same triangles as the bone's, pulled a hair toward the eye so they win its depth.
        Material tinted = boneMaterial(m_style);
        tinted.color = m_style.fragmentSelected;
        applyMaterial(mesh, tinted);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -2.0f);
        glDepthFunc(GL_LEQUAL);
        drawMesh(*content.selectedFragment);
        glDepthFunc(GL_LESS);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    for (const PlateDrawItem& plate : content.plates) {
        if (plate.mesh != nullptr) {
            applyMaterial(mesh, plateMaterial(m_style, plate.look));
            applyGapColours(mesh, m_style, plate);
            drawMesh(*plate.mesh);
        }
    }
    glDisable(GL_CULL_FACE);

    drawGuides(content, camera, view, projection, viewSize);
    drawTranslucent(content, camera, view, projection, viewSize);
    drawRings(content, camera, view, projection, viewSize);
    drawMarkers(content, camera, view, projection, viewSize);
    if (content.showInset) {
        drawInset(camera, glm::ivec4(viewport.x, bottom, viewport.z, viewport.w));
    }

    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glViewport(0, 0, framebufferSize.x, framebufferSize.y);
}

void SceneRenderer::drawMarkers(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                                const glm::mat4& projection, glm::ivec2 viewSize)
{
    std::vector<float> points;
    points.reserve(3 * (content.markers.size() + 1));
    for (const glm::vec3& marker : content.markers) {
        points.insert(points.end(), {marker.x, marker.y, marker.z});
    }
    if (content.centre) {
        points.insert(points.end(), {content.centre->x, content.centre->y, content.centre->z});
    }
    if (points.empty()) {
        return;
    }
    m_programs->points.upload(points);

    const ShaderProgram& marker = m_programs->marker;
    marker.use();
    marker.set("uView", view);
    marker.set("uProjection", projection);
    // Lift by a plate's thickness and by twice the sprite's radius in mm at its
    // depth, so a sprite on a steep slope is not cut by the bone it sits on.
    marker.set("uLift", 1.5f);
    marker.set("uLiftPerPixel", 2.0f * 2.0f * std::tan(glm::radians(camera.fovyDegrees()) * 0.5f) /
                                    static_cast<float>(viewSize.y));
    glEnable(GL_PROGRAM_POINT_SIZE);

    const auto markerCount = static_cast<GLsizei>(content.markers.size());
    marker.set("uDiameter", crowdedDiameter(content.markers, camera, viewSize, m_style.markerDiameter));
    marker.set("uColor", m_style.marker);
    marker.set("uOutline", 0.3f * m_style.marker);
    m_programs->points.draw(GL_POINTS, 0, markerCount);
    if (content.hoveredMarker >= 0 && content.hoveredMarker < markerCount) {
        marker.set("uDiameter", m_style.hoveredMarkerDiameter);
        marker.set("uColor", m_style.markerHovered);
        marker.set("uOutline", glm::vec3(1.0f));
        m_programs->points.draw(GL_POINTS, content.hoveredMarker, 1);
    }
    if (content.centre) {
        marker.set("uDiameter", m_style.centreDiameter);
        marker.set("uColor", m_style.centre);
        marker.set("uOutline", glm::vec3(1.0f));
        m_programs->points.draw(GL_POINTS, markerCount, 1);
    }
    glDisable(GL_PROGRAM_POINT_SIZE);
}

void SceneRenderer::drawInset(const Camera& camera, glm::ivec4 glViewportRect)
{
    constexpr int margin = 8;
    const int size = std::min({m_style.insetSize, glViewportRect.z / 3, glViewportRect.w / 3});
    if (size < 24) {
        return; // too small to read
    }
    const std::vector<float> triangles =
        orientationInsetTriangles(camera.orientation(), static_cast<float>(size));
    m_programs->inset.upload(triangles);

    const int x = glViewportRect.x + glViewportRect.z - size - margin;
    const int y = glViewportRect.y + margin;
    glViewport(x, y, size, size);
    glScissor(x, y, size, size);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Keep the destination's alpha at 1 so screenshots stay opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_programs->overlay.use();
    m_programs->inset.draw(GL_TRIANGLES, 0, m_programs->inset.vertexCount());
    glEnable(GL_DEPTH_TEST);
}

} // namespace platefit
