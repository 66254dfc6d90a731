// The bone's fragments in the scene: the mirrored bone (a ghost) and the mirror
// plane blended over what is drawn, testing depth without writing it, so the
// bone in front of them hides them and they tint the bone behind (the ghost
// only where it stands out of the bone); the handle's rings last, seen through
// the bone like the markers, the one under the mouse wider. The selected
// fragment's tint is drawn with the bone (scene_renderer.cpp).
#include "render/detail/line_builder.h"
#include "render/detail/scene_materials.h"
#include "render/detail/scene_programs.h"

namespace platefit {

namespace {

constexpr float kPlaneOutlinePixels = 1.5f;

// Blending that keeps the destination's alpha at 1, so screenshots stay opaque.
void blendOver()
{
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
}

void stopBlending()
{
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

// The guide program in use with the scene's transforms; the buffer it draws from.
StreamBuffer& useGuides(SceneRenderer::Programs& programs, const glm::mat4& view, const glm::mat4& projection)
{
    programs.guide.use();
    programs.guide.set("uView", view);
    programs.guide.set("uProjection", projection);
    return programs.guides;
}

} // namespace

void SceneRenderer::drawTranslucent(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                                    const glm::mat4& projection, glm::ivec2 viewSize)
{
    if (content.ghost != nullptr) {
        blendOver();
        const ShaderProgram& mesh = m_programs->mesh;
        mesh.use();
        Material ghost = boneMaterial(m_style);
        ghost.color = m_style.ghost;
        applyMaterial(mesh, ghost);
        mesh.set("uGapMode", 0);
        mesh.set("uOpacity", m_style.ghostOpacity);
        // Pushed a hair back: where the mirror image lies on the bone (the healthy
        // side, mirrored onto its twin) the bone wins; it shows where it stands out.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 4.0f);
        // Its front faces only, closed or not: one veil, not the far side seen through the near.
        glEnable(GL_CULL_FACE);
        content.ghost->draw();
        glDisable(GL_POLYGON_OFFSET_FILL);
        mesh.set("uOpacity", 1.0f);
        glDisable(GL_CULL_FACE);
        stopBlending();
    }
    if (!content.mirrorPlane) {
        return;
    }
    const std::array<glm::vec3, 4>& corners = *content.mirrorPlane;
    const glm::vec3 colour = m_style.mirrorPlane;
    const float alpha = m_style.mirrorPlaneOpacity;
    std::vector<float> square;
    for (std::size_t corner : {0u, 1u, 2u, 0u, 2u, 3u}) {
        const glm::vec3& p = corners[corner];
        square.insert(square.end(), {p.x, p.y, p.z, colour.r, colour.g, colour.b, alpha});
    }
    LineBuilder outline(camera, viewSize);
    outline.addLoop({corners.begin(), corners.end()}, colour, kPlaneOutlinePixels);
    StreamBuffer& buffer = useGuides(*m_programs, view, projection);
    blendOver();
    buffer.upload(square);
    buffer.draw(GL_TRIANGLES, 0, buffer.vertexCount());
    glDisable(GL_BLEND);
    glDepthFunc(GL_LEQUAL);
    buffer.upload(outline.vertices());
    buffer.draw(GL_TRIANGLES, 0, buffer.vertexCount());
    glDepthFunc(GL_LESS);
    stopBlending();
}

void SceneRenderer::drawRings(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                              const glm::mat4& projection, glm::ivec2 viewSize)
{
    if (content.rings.empty()) {
        return;
    }
    LineBuilder lines(camera, viewSize);
    for (std::size_t r = 0; r < content.rings.size(); ++r) {
        const glm::vec3 colour = m_style.ringColours[r % m_style.ringColours.size()];
        const float width =
            static_cast<int>(r) == content.hoveredRing ? m_style.hoveredRingWidth : m_style.ringWidth;
        lines.addLoop(ringPoints(content.rings[r]), colour, width);
    }
    StreamBuffer& buffer = useGuides(*m_programs, view, projection);
    glDisable(GL_DEPTH_TEST);
    buffer.upload(lines.vertices());
    buffer.draw(GL_TRIANGLES, 0, buffer.vertexCount());
    glEnable(GL_DEPTH_TEST);
}

} // namespace platefit
