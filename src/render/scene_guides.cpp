// The scene's guides: span strips (outlined, hatched at 45 degrees) and screw
// axes, as lines widened on the CPU to a width in pixels (a core profile draws
// lines one pixel wide only). They test depth without writing it; a screw's
// part inside the bone is drawn again, dimmer, where the bone hides it.
#include <algorithm>
#include <cmath>
#include <vector>

#include "render/detail/line_builder.h"
#include "render/detail/scene_programs.h"

namespace platefit {

namespace {

constexpr float kHatchSpacing = 1.5f; // mm between a strip's hatch lines
constexpr float kStripLift = 0.05f;   // mm off the centreline, above the bone's edge where the span starts

// The strip's outline and its hatch lines at 45 degrees to the path.
void addStrip(LineBuilder& lines, const SpanStrip& strip, glm::vec3 colour, float widthPixels)
{
    const glm::vec3 lift = kStripLift * strip.normal;
    const glm::vec3 from = strip.from + lift;
    const glm::vec3 to = strip.to + lift;
    const float length = glm::length(to - from);
    if (length < 1e-4f) {
        return;
    }
    const glm::vec3 along = (to - from) / length;
    const glm::vec3 across = glm::normalize(glm::cross(strip.normal, along));
    const float half = 0.5f * strip.width;
    const auto at = [&](float u, float v) { return from + u * along + v * across; };
    lines.add(at(0, -half), at(length, -half), colour, widthPixels);
    lines.add(at(0, half), at(length, half), colour, widthPixels);
    lines.add(at(0, -half), at(0, half), colour, widthPixels);
    lines.add(at(length, -half), at(length, half), colour, widthPixels);
    // Lines u - v = c from the side v = -half to v = +half, cut at the strip's ends.
    for (float c = kHatchSpacing - 2.0f * half; c < length; c += kHatchSpacing) {
        const float t0 = std::max(0.0f, -c);
        const float t1 = std::min(2.0f * half, length - c);
        if (t1 > t0) {
            lines.add(at(c + t0, t0 - half), at(c + t1, t1 - half), colour, 0.75f * widthPixels);
        }
    }
}

} // namespace

void SceneRenderer::drawGuides(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                               const glm::mat4& projection, glm::ivec2 viewSize)
{
    if (content.spans.empty() && content.screws.empty()) {
        return;
    }
    const ShaderProgram& guide = m_programs->guide;
    guide.use();
    guide.set("uView", view);
    guide.set("uProjection", projection);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_LEQUAL);
    LineBuilder lines(camera, viewSize);
    for (const SpanStrip& strip : content.spans) {
        addStrip(lines, strip, m_style.span, m_style.spanLineWidth);
    }
    for (const ScrewAxis& screw : content.screws) {
        lines.add(screw.head, screw.tip, m_style.screw, m_style.screwLineWidth);
    }
    StreamBuffer& buffer = m_programs->guides;
    buffer.upload(lines.vertices());
    buffer.draw(GL_TRIANGLES, 0, buffer.vertexCount());
    // Where the bone (or a plate) is in front: the screws inside it, seen through.
    lines.clear();
    for (const ScrewAxis& screw : content.screws) {
        lines.add(screw.head, screw.tip, m_style.screwHidden, m_style.screwLineWidth - 1.0f);
    }
    if (!lines.vertices().empty()) {
        glDepthFunc(GL_GREATER);
        buffer.upload(lines.vertices());
        buffer.draw(GL_TRIANGLES, 0, buffer.vertexCount());
    }
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
}

} // namespace platefit
