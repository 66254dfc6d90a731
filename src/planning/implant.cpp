// The implant builder: ring elements placed at the hole positions by arc length
// along the baseline and turned with quaternions (normal first, then the port
// direction), joined by rectangular bridges that follow the baseline samples and
// share the rings' port vertices, so each plate is one closed shell.
#include "planning/implant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "planning/catalog_rings.h"

namespace platefit {

namespace {

// A point of the baseline with its unit normal and unit tangent toward +s,
// the tangent perpendicular to the normal.
struct Frame {
    glm::vec3 p;
    glm::vec3 n;
    glm::vec3 t;

    glm::vec3 lateral() const { return glm::cross(t, n); }
};

// A bridge's cross-section as four shell vertices: bottom -L, bottom +L, top +L,
// top -L, with L = t x n. Joining two in this order faces the tube outward.
using Section = std::array<std::uint32_t, 4>;

glm::vec3 tangentPart(const glm::vec3& v, const glm::vec3& n)
{
    return glm::normalize(v - glm::dot(v, n) * n);
}

// Central differences; one-sided at the two ends.
std::vector<glm::vec3> sampleTangents(const std::vector<BaselineSample>& samples)
{
    std::vector<glm::vec3> tangents(samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const std::size_t before = k == 0 ? 0 : k - 1;
        const std::size_t after = std::min(k + 1, samples.size() - 1);
        tangents[k] = tangentPart(samples[after].p - samples[before].p, samples[k].n);
    }
    return tangents;
}

Frame sampleFrame(const std::vector<BaselineSample>& samples, const std::vector<glm::vec3>& tangents,
                  std::size_t k)
{
    return {samples[k].p, samples[k].n, tangents[k]};
}

// The baseline at arc length s, interpolated between the samples around it.
Frame frameAt(const std::vector<BaselineSample>& samples, const std::vector<glm::vec3>& tangents, float s)
{
    const auto after =
        std::upper_bound(samples.begin(), samples.end(), s,
                         [](float value, const BaselineSample& sample) { return value < sample.s; });
    const std::size_t hi = std::clamp<std::size_t>(after - samples.begin(), 1, samples.size() - 1);
    const std::size_t lo = hi - 1;
    const float u = std::clamp((s - samples[lo].s) / (samples[hi].s - samples[lo].s), 0.0f, 1.0f);
    const glm::vec3 n = glm::normalize(glm::mix(samples[lo].n, samples[hi].n, u));
    return {glm::mix(samples[lo].p, samples[hi].p, u), n,
            tangentPart(glm::mix(tangents[lo], tangents[hi], u), n)};
}

// The ring's rotation: local +Y onto the normal, then about the normal so local
// +Z points along `forward` (a tangent direction).
glm::quat ringRotation(const Frame& frame, const glm::vec3& forward)
{
    const glm::quat alignNormal(glm::vec3(0.0f, 1.0f, 0.0f), frame.n);
    const glm::vec3 z = alignNormal * glm::vec3(0.0f, 0.0f, 1.0f);
    const float angle = std::atan2(glm::dot(glm::cross(z, forward), frame.n), glm::dot(z, forward));
    return glm::angleAxis(angle, frame.n) * alignNormal;
}

// Sorts a placed port's four vertices into the Section order of the bridge
// running along frame.t.
Expected<Section> portSection(const TriMesh& shell, const RingPort& port, std::uint32_t base,
                              const Frame& frame, float thickness)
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

Section addSection(TriMesh& shell, const Frame& frame, float halfWidth, float thickness)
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

glm::vec3 bottomMiddle(const TriMesh& shell, const Section& section)
{
    return 0.5f * (shell.positions[section[0]] + shell.positions[section[1]]);
}

// A placed ring: its frame and the sections of its ports toward -s and +s.
struct PlacedRing {
    Frame frame;
    std::optional<Section> towardMinus;
    std::optional<Section> towardPlus;
};

std::string millimetres(float value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", value);
    return text;
}

Status checkBaseline(const PlateSpec& plate, const Baseline& baseline)
{
    if (!baseline.complete()) {
        return fail("cannot build " + plate.article + ": " + baseline.problem);
    }
    const std::vector<BaselineSample>& samples = baseline.samples;
    if (samples.size() < 2) {
        return fail("cannot build " + plate.article + ": the baseline has fewer than two samples");
    }
    for (std::size_t k = 1; k < samples.size(); ++k) {
        if (!(samples[k].s > samples[k - 1].s)) {
            return fail("cannot build " + plate.article + ": baseline samples are not ordered by arc length");
        }
    }
    const float half = 0.5f * plate.overallLength();
    constexpr float slack = 1e-3f; // mm; arc lengths are summed in float
    if (samples.front().s > -half + slack || samples.back().s < half - slack) {
        return fail("cannot build " + plate.article + ": the baseline covers " +
                    millimetres(samples.front().s) + " to " + millimetres(samples.back().s) +
                    " mm but the plate is shorter than needed: it spans " + millimetres(-half) + " to " +
                    millimetres(half) + " mm");
    }
    return Done{};
}

} // namespace

Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline)
{
    if (Status ok = checkBaseline(plate, baseline); !ok) {
        return fail(ok.error());
    }
    if (Status fits = checkRingsFit(plate, rings); !fits) {
        return fail(fits.error());
    }
    const std::vector<BaselineSample>& samples = baseline.samples;
    const std::vector<glm::vec3> tangents = sampleTangents(samples);
    const std::vector<float> offsets = plate.holeOffsets();

    Implant implant;
    TriMesh& shell = implant.shell;
    std::vector<PlacedRing> placed;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        const bool first = i == 0;
        const RingElement& element = first || i + 1 == offsets.size() ? rings.end : rings.middle;
        const Frame frame = frameAt(samples, tangents, offsets[i]);
        // An end ring's one port (-Z) faces the plate's centre: at the first
        // ring that is +s, so its local +Z turns to -s.
        const glm::quat rotation = ringRotation(frame, first ? -frame.t : frame.t);
        const auto base = static_cast<std::uint32_t>(shell.positions.size());
        for (const glm::vec3& p : element.mesh.positions) {
            shell.positions.push_back(frame.p + rotation * p);
        }
        for (const glm::uvec3& t : element.mesh.triangles) {
            shell.triangles.push_back(t + glm::uvec3(base));
        }
        PlacedRing ring{frame, std::nullopt, std::nullopt};
        for (const RingPort& port : element.ports) {
            Expected<Section> section = portSection(shell, port, base, frame, plate.thickness);
            if (!section) {
                return fail(section.error());
            }
            const bool plus = glm::dot(rotation * port.direction, frame.t) > 0.0f;
            (plus ? ring.towardPlus : ring.towardMinus) = *section;
        }
        placed.push_back(ring);
        implant.rings.push_back({frame.p, frame.n, -frame.n, offsets[i]});
    }

    // Samples this close to a port's end plane would make sliver triangles.
    const float margin =
        0.25f * (samples.back().s - samples.front().s) / static_cast<float>(samples.size() - 1);
    for (std::size_t i = 0; i + 1 < placed.size(); ++i) {
        const PlacedRing& from = placed[i];
        const PlacedRing& to = placed[i + 1];
        if (!from.towardPlus || !to.towardMinus) {
            return fail("the ring elements have no ports facing each other along the plate");
        }
        const glm::vec3 start = bottomMiddle(shell, *from.towardPlus);
        const glm::vec3 end = bottomMiddle(shell, *to.towardMinus);
        Section previous = *from.towardPlus;
        for (std::size_t k = 0; k < samples.size(); ++k) {
            const glm::vec3& p = samples[k].p;
            if (samples[k].s > offsets[i] && samples[k].s < offsets[i + 1] &&
                glm::dot(p - start, from.frame.t) > margin && glm::dot(p - end, to.frame.t) < -margin) {
                const Section section = addSection(shell, sampleFrame(samples, tangents, k),
                                                   0.5f * plate.barWidth, plate.thickness);
                joinSections(shell, previous, section);
                previous = section;
            }
        }
        joinSections(shell, previous, *to.towardMinus);
    }
    computeVertexNormals(shell);
    return implant;
}

} // namespace platefit
