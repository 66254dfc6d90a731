// Stitching a plate's shell: ports sorted into bar sections, sections added
// and joined, ring elements turned into place.
#include "planning/plate/detail/shell_parts.h"

namespace platefit {

Expected<Section> portSection(const TriMesh& shell, const RingPort& port, std::uint32_t base,
                              const BarFrame& frame, float thickness)
{
    Section section{};
    std::array<bool, 4> filled{};
    for (std::uint32_t v : port.loop) {
        const glm::vec3 offset = shell.positions[base + v] - frame.p;
        const bool top = glm::dot(offset, frame.n) > 0.5f * thickness;
        const bool plus = glm::dot(offset, frame.lateral()) > 0.0f;
        const int slot = top ? (plus ? 2 : 3) : (plus ? 1 : 0);
        if (filled[slot]) {
            return fail("ring port '" + port.name + "' is not a bar-width x thickness rectangle");
        }
        filled[slot] = true;
        section[slot] = base + v;
    }
    return section;
}

Section addSection(TriMesh& shell, const BarFrame& frame, float halfWidth, float thickness)
{
    const auto first = static_cast<std::uint32_t>(shell.positions.size());
    const glm::vec3 side = halfWidth * frame.lateral();
    const glm::vec3 up = thickness * frame.n;
    shell.positions.insert(shell.positions.end(),
                           {frame.p - side, frame.p + side, frame.p + side + up, frame.p - side + up});
    return {first, first + 1, first + 2, first + 3};
}

void joinSections(TriMesh& shell, const Section& a, const Section& b)
{
    for (int m = 0; m < 4; ++m) {
        const int next = (m + 1) % 4;
        shell.triangles.push_back({a[m], b[m], b[next]});
        shell.triangles.push_back({a[m], b[next], a[next]});
    }
}

glm::quat ringRotation(const RingPose& pose)
{
    const glm::quat alignNormal(glm::vec3(0.0f, 1.0f, 0.0f), pose.normal);
    const glm::vec3 z = alignNormal * glm::vec3(0.0f, 0.0f, 1.0f);
    const float angle =
        std::atan2(glm::dot(glm::cross(z, pose.forward), pose.normal), glm::dot(z, pose.forward));
    return glm::angleAxis(angle, pose.normal) * alignNormal;
}

} // namespace platefit
