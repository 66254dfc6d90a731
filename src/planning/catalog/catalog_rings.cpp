// Element geometry: a rim of the ring's outer diameter with a rectangular tab
// per port and, for a ring, a cylindrical screw hole and a conical
// countersink (a node is closed on top and bottom instead), all as one shell
// that is open only at the ports' end faces.
#include "planning/catalog/catalog_rings.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>

#include "planning/catalog/detail/catalog_io.h"

namespace platefit {

namespace {

// Around the hole and the rim: a 7.5 degree step, 0.005 mm chord error on the rim.
constexpr int segments = 48;
// The catalog gives the countersink's diameter only; its cone has the usual
// 90 degree screw-head angle.
constexpr float countersinkHalfAngleDegrees = 45.0f;
constexpr float twoPi = glm::two_pi<float>();

struct RimPoint {
    float angle; // about +Y in the XZ plane, from +X toward +Z, in [0, 2 pi)
    glm::vec2 xz;
    int opensPort; // index of the port whose open end face starts here, or -1
};

float wrapAngle(float angle)
{
    angle = std::fmod(angle, twoPi);
    return angle < 0.0f ? angle + twoPi : angle;
}

float angularDistance(float a, float b)
{
    const float d = wrapAngle(a - b);
    return std::min(d, twoPi - d);
}

glm::vec3 at(glm::vec2 xz, float y) { return {xz.x, y, xz.y}; }

// Triangulates the band between two closed loops of increasing angle (the inner
// one starting at angle 0) by always advancing the loop whose next vertex comes
// first; the triangles face -Y unless `up`.
void zipBand(std::vector<glm::uvec3>& triangles, const std::vector<float>& outerAngles,
             std::uint32_t outerBase, std::uint32_t innerBase, bool up)
{
    const auto m = static_cast<std::uint32_t>(outerAngles.size());
    const auto n = static_cast<std::uint32_t>(segments);
    const float step = twoPi / segments;
    auto outerAngle = [&](std::uint32_t i) { return i < m ? outerAngles[i] : outerAngles[0] + twoPi; };
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        triangles.push_back(up ? glm::uvec3(a, c, b) : glm::uvec3(a, b, c));
    };
    std::uint32_t i = 0;
    std::uint32_t j = 0;
    while (i < m || j < n) {
        const bool advanceOuter = j == n || (i < m && outerAngle(i + 1) <= step * static_cast<float>(j + 1));
        if (advanceOuter) {
            emit(outerBase + i, outerBase + (i + 1) % m, innerBase + j % n);
            ++i;
        } else {
            emit(outerBase + i % m, innerBase + (j + 1) % n, innerBase + j);
            ++j;
        }
    }
}

} // namespace

RingDimensions ringDimensions(const PlateSpec& plate)
{
    return {plate.thickness, plate.ringOuterDiameter, plate.holeDiameter, plate.countersinkDiameter,
            plate.barWidth};
}

Expected<RingDimensions> sharedRingDimensions(const std::vector<PlateSpec>& plates)
{
    if (plates.empty()) {
        return fail("the plate catalog is empty");
    }
    const RingDimensions shared = ringDimensions(plates.front());
    for (const PlateSpec& plate : plates) {
        if (!(ringDimensions(plate) == shared)) {
            return fail("plate '" + plate.id + "' has other ring dimensions than '" + plates.front().id +
                        "'; one ring set serves the whole catalog");
        }
    }
    return shared;
}

namespace {

// The rim of an element: its points around +Y, sorted by angle, each a vertex
// at the bottom and one at the top.
struct Rim {
    std::vector<RimPoint> points;
    std::uint32_t bottom = 0; // the first bottom vertex; the top ones follow the bottom ones
    std::uint32_t top = 0;
};

float junctionAngleOf(const RingDimensions& dims)
{
    return std::asin(0.5f * dims.barWidth / (0.5f * dims.outerDiameter));
}

// Adds the rim's vertices (bottom, then top) to `ring`.
Expected<Rim> addRim(const RingDimensions& dims, const std::vector<glm::vec3>& portAxes, RingElement& ring)
{
    const float radius = 0.5f * dims.outerDiameter;
    const float halfWidth = 0.5f * dims.barWidth;
    const float step = twoPi / segments;
    // The tab's side meets the rim at junctionAngle; its end corners sit at cornerAngle.
    const float junctionAngle = junctionAngleOf(dims);
    const float cornerAngle = std::atan2(halfWidth, radius);
    const float keepClear = 0.5f * minPortAngle(dims); // no sliver next to a junction

    Rim rim;
    std::vector<float> portAngles;
    for (std::size_t k = 0; k < portAxes.size(); ++k) {
        const glm::vec3 axis = portAxes[k];
        if (std::abs(axis.y) > 1e-6f || std::abs(glm::length(axis) - 1.0f) > 1e-6f) {
            return fail("a ring port must be a unit axis in the XZ plane");
        }
        const float alpha = wrapAngle(std::atan2(axis.z, axis.x));
        for (std::size_t other = 0; other < k; ++other) {
            if (portAngleBetween(axis, portAxes[other]) < 2.0f * keepClear) {
                return fail("ring ports are too close together for the bar width");
            }
        }
        portAngles.push_back(alpha);
        const glm::vec2 d(axis.x, axis.z);
        const glm::vec2 lateral(-d.y, d.x);
        const float rimReach = std::sqrt(radius * radius - halfWidth * halfWidth);
        const int port = static_cast<int>(k);
        rim.points.push_back({wrapAngle(alpha - junctionAngle), rimReach * d - halfWidth * lateral, -1});
        rim.points.push_back({wrapAngle(alpha - cornerAngle), radius * d - halfWidth * lateral, port});
        rim.points.push_back({wrapAngle(alpha + cornerAngle), radius * d + halfWidth * lateral, -1});
        rim.points.push_back({wrapAngle(alpha + junctionAngle), rimReach * d + halfWidth * lateral, -1});
    }
    for (int k = 0; k < segments; ++k) {
        const float phi = step * static_cast<float>(k);
        const bool underTab = std::any_of(portAngles.begin(), portAngles.end(), [&](float alpha) {
            return angularDistance(phi, alpha) < keepClear;
        });
        if (!underTab) {
            rim.points.push_back({phi, radius * glm::vec2(std::cos(phi), std::sin(phi)), -1});
        }
    }
    std::sort(rim.points.begin(), rim.points.end(),
              [](const RimPoint& a, const RimPoint& b) { return a.angle < b.angle; });

    const auto m = static_cast<std::uint32_t>(rim.points.size());
    rim.bottom = static_cast<std::uint32_t>(ring.mesh.positions.size());
    rim.top = rim.bottom + m;
    for (float y : {0.0f, dims.thickness}) {
        for (const RimPoint& point : rim.points) {
            ring.mesh.positions.push_back(at(point.xz, y));
        }
    }
    return rim;
}

// The rim's side wall, open at each port's end face, and the ports.
void addRimWall(const Rim& rim, const std::vector<glm::vec3>& portAxes, RingElement& ring)
{
    const auto m = static_cast<std::uint32_t>(rim.points.size());
    ring.ports.resize(portAxes.size());
    for (std::uint32_t i = 0; i < m; ++i) {
        const std::uint32_t next = (i + 1) % m;
        if (rim.points[i].opensPort >= 0) {
            const auto k = static_cast<std::size_t>(rim.points[i].opensPort);
            ring.ports[k] = {portName(portAxes[k]),
                             portAxes[k],
                             {rim.bottom + i, rim.top + i, rim.top + next, rim.bottom + next}};
            continue;
        }
        ring.mesh.triangles.push_back({rim.bottom + i, rim.top + i, rim.top + next});
        ring.mesh.triangles.push_back({rim.bottom + i, rim.top + next, rim.bottom + next});
    }
}

std::vector<float> anglesOf(const Rim& rim)
{
    std::vector<float> angles;
    for (const RimPoint& point : rim.points) {
        angles.push_back(point.angle);
    }
    return angles;
}

} // namespace

float minPortAngle(const RingDimensions& dims)
{
    // A quarter of a segment on each side of a tab keeps a rim vertex off the junction.
    return 2.0f * (junctionAngleOf(dims) + 0.25f * (twoPi / segments));
}

float portAngleBetween(const glm::vec3& a, const glm::vec3& b)
{
    return angularDistance(wrapAngle(std::atan2(a.z, a.x)), wrapAngle(std::atan2(b.z, b.x)));
}

Expected<RingElement> generateRing(const RingDimensions& dims, const std::vector<glm::vec3>& portAxes)
{
    const float radius = 0.5f * dims.outerDiameter;
    const float holeRadius = 0.5f * dims.holeDiameter;
    const float sinkRadius = 0.5f * dims.countersinkDiameter;
    const float halfWidth = 0.5f * dims.barWidth;
    const float sinkDepth = (sinkRadius - holeRadius) / std::tan(glm::radians(countersinkHalfAngleDegrees));
    if (!(holeRadius < sinkRadius && sinkRadius < radius && halfWidth < radius &&
          sinkDepth < dims.thickness)) {
        return fail("ring dimensions do not fit: need hole < countersink < outer diameter, bar width < outer "
                    "diameter and a countersink shallower than the plate");
    }
    RingElement ring;
    const Expected<Rim> rim = addRim(dims, portAxes, ring);
    if (!rim) {
        return fail(rim.error());
    }
    TriMesh& mesh = ring.mesh;
    const float step = twoPi / segments;
    const auto n = static_cast<std::uint32_t>(segments);
    const std::uint32_t holeBottom = static_cast<std::uint32_t>(mesh.positions.size()),
                        holeTop = holeBottom + n, sinkTop = holeBottom + 2 * n;
    const struct {
        float radius, y;
    } circles[] = {
        {holeRadius, 0.0f}, {holeRadius, dims.thickness - sinkDepth}, {sinkRadius, dims.thickness}};
    for (const auto& circle : circles) {
        for (std::uint32_t j = 0; j < n; ++j) {
            const float phi = step * static_cast<float>(j);
            mesh.positions.push_back(at(circle.radius * glm::vec2(std::cos(phi), std::sin(phi)), circle.y));
        }
    }
    const std::vector<float> rimAngles = anglesOf(*rim);
    zipBand(mesh.triangles, rimAngles, rim->bottom, holeBottom, false);
    zipBand(mesh.triangles, rimAngles, rim->top, sinkTop, true);
    addRimWall(*rim, portAxes, ring);
    // The hole's cylinder, then the countersink cone, both facing the screw axis.
    for (const auto& [lower, upper] : {std::pair{holeBottom, holeTop}, std::pair{holeTop, sinkTop}}) {
        for (std::uint32_t j = 0; j < n; ++j) {
            const std::uint32_t next = (j + 1) % n;
            mesh.triangles.push_back({lower + j, lower + next, upper + next});
            mesh.triangles.push_back({lower + j, upper + next, upper + j});
        }
    }
    return ring;
}

Expected<RingElement> generateNode(const RingDimensions& dims, const std::vector<glm::vec3>& portAxes)
{
    if (!(0.5f * dims.barWidth < 0.5f * dims.outerDiameter && dims.thickness > 0.0f)) {
        return fail("node dimensions do not fit: need bar width < outer diameter and a positive thickness");
    }
    RingElement node;
    const Expected<Rim> rim = addRim(dims, portAxes, node);
    if (!rim) {
        return fail(rim.error());
    }
    // Bottom and top closed by a fan from the centre: no screw goes through a node.
    TriMesh& mesh = node.mesh;
    const std::uint32_t centreBottom = static_cast<std::uint32_t>(mesh.positions.size());
    const std::uint32_t centreTop = centreBottom + 1;
    mesh.positions.push_back({0.0f, 0.0f, 0.0f});
    mesh.positions.push_back({0.0f, dims.thickness, 0.0f});
    const auto m = static_cast<std::uint32_t>(rim->points.size());
    for (std::uint32_t i = 0; i < m; ++i) {
        const std::uint32_t next = (i + 1) % m;
        mesh.triangles.push_back({rim->bottom + i, rim->bottom + next, centreBottom});
        mesh.triangles.push_back({rim->top + i, centreTop, rim->top + next});
    }
    addRimWall(*rim, portAxes, node);
    return node;
}

Status checkRingsFit(const PlateSpec& plate, const RingSet& rings)
{
    constexpr float tolerance = 1e-3f; // the OBJ text keeps 1e-6 mm
    for (const RingElement* ring : {&rings.end, &rings.middle, &rings.angle}) {
        for (const RingPort& port : ring->ports) {
            glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
            glm::vec3 centroid(0.0f);
            for (std::uint32_t v : port.loop) {
                const glm::vec3& p = ring->mesh.positions[v];
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
                centroid += 0.25f * p;
            }
            const glm::vec3 lateral = glm::cross(glm::vec3(0, 1, 0), port.direction);
            const float width = std::abs(glm::dot(hi - lo, lateral));
            const float reach = glm::dot(centroid, port.direction);
            if (std::abs(hi.y - lo.y - plate.thickness) > tolerance ||
                std::abs(width - plate.barWidth) > tolerance ||
                std::abs(reach - 0.5f * plate.ringOuterDiameter) > tolerance) {
                return fail("plate '" + plate.id +
                            "': its thickness, bar width or ring diameter differ from "
                            "the ring elements (" +
                            port.name + " is " + std::to_string(width) + " x " + std::to_string(hi.y - lo.y) +
                            " mm at " + std::to_string(reach) + " mm)");
            }
        }
    }
    return Done{};
}

} // namespace platefit
