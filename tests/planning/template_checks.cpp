// Shared steps of the bending template tests (see template_checks.h).
#include "planning/template_checks.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"
#include "support/test_files.h"

namespace platefit::test {

std::shared_ptr<const Surface> templateSkull()
{
    const auto path = sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string() << " is absent");
        return nullptr;
    }
    Expected<LoadedMesh> loaded = loadMesh(path);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error());
    return surfaceOf(std::move(loaded->mesh));
}

std::vector<PlateGeometry> buildPlatesFor(const Surface& bone, const std::vector<PlannedPlate>& planned)
{
    std::vector<PlateGeometry> built;
    for (const PlannedPlate& plate : planned) {
        built.push_back(buildAndCheck(bone, plate));
    }
    return built;
}

std::vector<BendingTemplate> templatesOf(const Surface& bone, const std::vector<PlannedPlate>& planned,
                                         const std::vector<PlateGeometry>& built,
                                         const TemplateOptions& options)
{
    std::vector<TemplatePlate> plates;
    for (std::size_t i = 0; i < built.size(); ++i) {
        REQUIRE(built[i].implant);
        plates.push_back({i + 1, builtinCatalog().find(planned[i].id), &*built[i].implant});
    }
    auto templates = buildTemplates(bone, plates, options);
    REQUIRE_MESSAGE(templates.ok(), templates.error());
    return std::move(*templates);
}

void checkPrintable(const TriMesh& shell)
{
    const ShellCheck check = checkShell(shell);
    CHECK(check.boundaryEdges == 0);
    CHECK(check.nonManifoldEdges == 0);
    CHECK(check.misorientedEdges == 0);
    CHECK(check.components == 1);
    CHECK(check.volume > 0.0);
    CHECK_FALSE(findSelfCrossing(shell, 1e-4f));
}

void checkEdgesPaired(const TriMesh& shell)
{
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> runs; // directed edge -> triangles running it
    double volume = 0.0;
    for (const glm::uvec3& t : shell.triangles) {
        for (int i = 0; i < 3; ++i) {
            ++runs[{t[i], t[(i + 1) % 3]}];
        }
        const glm::dvec3 a(shell.positions[t.x]), b(shell.positions[t.y]), c(shell.positions[t.z]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    std::size_t unpaired = 0;
    for (const auto& [edge, count] : runs) {
        const auto back = runs.find({edge.second, edge.first});
        if (count != 1 || back == runs.end() || back->second != 1) {
            ++unpaired;
        }
    }
    CHECK(unpaired == 0);
    CHECK(volume > 0.0);
}

void checkRingsStandOffByTheirGap(const TriMesh& shell, const PlateGeometry& plate)
{
    REQUIRE(plate.implant);
    REQUIRE(plate.fit);
    const auto model = surfaceOf(shell);
    for (std::size_t i = 0; i < plate.implant->rings.size(); ++i) {
        CAPTURE(i);
        const ImplantRing& ring = plate.implant->rings[i];
        const auto hit = model->pick({ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 20.0f});
        CHECK(hit);
        if (!hit) {
            continue;
        }
        CAPTURE(plate.fit->rings[i].gapMm);
        CHECK(std::abs((hit->distance - 0.5f) - plate.fit->rings[i].gapMm) <= 0.05f);
    }
}

namespace {

struct Circle {
    glm::dvec2 centre{0.0};
    double radius = 0.0;
};

// The least-squares circle through points (Kasa's fit: x^2 + y^2 + D x + E y + F = 0).
Circle fitCircle(const std::vector<glm::dvec2>& points)
{
    glm::dmat3 normal(0.0);
    glm::dvec3 right(0.0);
    for (const glm::dvec2& p : points) {
        const glm::dvec3 row(p.x, p.y, 1.0);
        normal += glm::outerProduct(row, row);
        right += -(p.x * p.x + p.y * p.y) * row;
    }
    const glm::dvec3 def = glm::inverse(normal) * right;
    const glm::dvec2 centre(-0.5 * def.x, -0.5 * def.y);
    return {centre, std::sqrt(glm::dot(centre, centre) - def.z)};
}

glm::dvec3 centroid(const std::vector<glm::vec3>& points)
{
    glm::dvec3 sum(0.0);
    for (const glm::vec3& p : points) {
        sum += glm::dvec3(p);
    }
    return sum / double(points.size());
}

// The vertices of the solid's top triangles.
std::set<std::uint32_t> topVerticesOf(const TemplateSolid& solid)
{
    std::set<std::uint32_t> vertices;
    for (std::size_t t = 0; t < solid.topTriangles; ++t) {
        for (int i = 0; i < 3; ++i) {
            vertices.insert(solid.mesh.triangles[t][i]);
        }
    }
    return vertices;
}

// The rim corners (on the top's triangles) and the far ones of a pilot hole's
// wall, and a blind hole's bottom centre: a far corner nearer the screw's
// axis than half the hole's radius.
struct HoleCorners {
    std::vector<glm::vec3> onTop, far;
    std::optional<glm::vec3> bottomCentre;
};

HoleCorners holeCorners(const TemplateSolid& solid, const PilotHoleWall& wall, const HoleAxis& ring,
                        const std::set<std::uint32_t>& topVertices)
{
    std::set<std::uint32_t> uses;
    for (std::size_t t = wall.first; t < wall.end; ++t) {
        for (int i = 0; i < 3; ++i) {
            uses.insert(solid.mesh.triangles[t][i]);
        }
    }
    HoleCorners corners;
    for (std::uint32_t v : uses) {
        const glm::vec3 p = solid.mesh.positions[v];
        const glm::vec3 w = p - ring.centre;
        const float radial = glm::length(w - glm::dot(w, ring.screwAxis) * ring.screwAxis);
        if (topVertices.count(v) != 0) {
            corners.onTop.push_back(p);
        } else if (radial < 0.25f * kPilotHoleDiameterMm) {
            CHECK_FALSE(corners.bottomCentre);
            corners.bottomCentre = p;
        } else {
            corners.far.push_back(p);
        }
    }
    return corners;
}

// The hole's axis from its wall: each far corner came down the axis from one
// on the top (the others on the top share a neighbour's), paired with the
// one whose line to it runs nearest the axis found so far, from the
// centroids' line.
glm::dvec3 measuredAxis(const HoleCorners& corners)
{
    glm::dvec3 axis = glm::normalize(centroid(corners.far) - centroid(corners.onTop));
    for (int pass = 0; pass < 3; ++pass) {
        glm::dvec3 sum(0.0);
        for (const glm::vec3& b : corners.far) {
            glm::dvec3 best(0.0);
            for (const glm::vec3& t : corners.onTop) {
                const glm::dvec3 line = glm::normalize(glm::dvec3(b) - glm::dvec3(t));
                best = glm::dot(line, axis) > glm::dot(best, axis) ? line : best;
            }
            sum += best;
        }
        axis = glm::normalize(sum);
    }
    return axis;
}

// A blind hole's bottom: square to the axis, at its stated depth below the
// rim's deepest corner, its centre on the axis where a ray down the axis
// first meets the template, and at least half a mm of the solid beyond it.
void checkBlindBottom(const HoleCorners& corners, const PilotHoleWall& wall, const HoleAxis& ring,
                      const TemplateSolid& solid, const Surface& model)
{
    REQUIRE(corners.bottomCentre);
    auto along = [&](const glm::vec3& p) { return glm::dot(p - ring.centre, ring.screwAxis); };
    float rimDeepest = -1e9f, farLeast = 1e9f, farMost = -1e9f;
    for (const glm::vec3& p : corners.onTop) {
        rimDeepest = std::max(rimDeepest, along(p));
    }
    for (const glm::vec3& p : corners.far) {
        farLeast = std::min(farLeast, along(p));
        farMost = std::max(farMost, along(p));
        CHECK(glm::dot(p, solid.up) - solid.baseLevel >= kPilotHoleClearanceMm - 1e-3f);
    }
    CHECK(farMost - farLeast < 0.01f);
    CHECK(std::abs(along(*corners.bottomCentre) - farMost) < 0.01f);
    const glm::vec3 off = *corners.bottomCentre - ring.centre - along(*corners.bottomCentre) * ring.screwAxis;
    CHECK(glm::length(off) < 0.01f);
    CHECK(std::abs((farMost - rimDeepest) - wall.blindDepthMm) < 0.01f);
    CHECK(wall.blindDepthMm >= kBlindPilotHoleShallowestMm);
    CHECK(wall.blindDepthMm <= kBlindPilotHoleDeepestMm);
    const auto bottom = model.pick({ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 200.0f});
    REQUIRE(bottom);
    CHECK(std::abs((bottom->distance - 0.5f) - farMost) < 0.02f);
    const auto beyond = model.pick({bottom->point + 1e-3f * ring.screwAxis, ring.screwAxis, 0.0f, 200.0f});
    CHECK(beyond);
    if (beyond) {
        CHECK(beyond->distance >= 0.5f);
    }
}

void checkPilotHole(const TemplateSolid& solid, const PilotHoleWall& wall, const HoleAxis& ring,
                    const Surface& model, const std::set<std::uint32_t>& topVertices)
{
    const HoleCorners corners = holeCorners(solid, wall, ring, topVertices);
    CHECK(corners.far.size() >= 16);
    REQUIRE(corners.far.size() <= corners.onTop.size());
    const glm::dvec3 axis = measuredAxis(corners);
    CHECK(degreesBetween(glm::vec3(axis), ring.screwAxis) < 0.5f);

    const glm::dvec3 e1 =
        glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 e2 = glm::cross(axis, e1);
    const glm::dvec3 origin = centroid(corners.onTop);
    std::vector<glm::dvec2> across;
    for (const auto* part : {&corners.onTop, &corners.far}) {
        for (const glm::vec3& p : *part) {
            across.push_back({glm::dot(glm::dvec3(p) - origin, e1), glm::dot(glm::dvec3(p) - origin, e2)});
        }
    }
    const Circle circle = fitCircle(across);
    CHECK(2.0 * circle.radius == doctest::Approx(1.5).epsilon(0.02 / 1.5));
    double farthest = 0.0;
    for (const glm::dvec2& p : across) {
        farthest = std::max(farthest, std::abs(glm::length(p - circle.centre) - circle.radius));
    }
    CHECK(farthest < 0.01);
    // The circle's centre is on the ring's axis.
    const glm::dvec3 centre = origin + circle.centre.x * e1 + circle.centre.y * e2;
    const glm::dvec3 fromRing = centre - glm::dvec3(ring.centre);
    CHECK(glm::length(fromRing -
                      glm::dot(fromRing, glm::dvec3(ring.screwAxis)) * glm::dvec3(ring.screwAxis)) < 0.05);

    if (wall.blindDepthMm == 0.0f) {
        // Through: its far corners are on the base, and the axis meets nothing.
        CHECK_FALSE(corners.bottomCentre);
        for (const glm::vec3& p : corners.far) {
            CHECK(std::abs(glm::dot(p, solid.up) - solid.baseLevel) < 1e-3f);
        }
        CHECK_FALSE(model.pick({ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 200.0f}));
    } else {
        checkBlindBottom(corners, wall, ring, solid, model);
    }
    // Bone may fall away under a ring by some mm: the top is cut to 5 mm
    // beyond where the axis meets it, 10 mm from the ring at most.
    CHECK(model.pick(
        {ring.centre - 0.5f * ring.screwAxis + 1.0f * glm::vec3(e1), ring.screwAxis, 0.0f, 3.0f * kPilotHoleReachMm}));
}

} // namespace

void checkPilotHoleWall(const TemplateSolid& solid, const PilotHoleWall& wall, const HoleAxis& axis)
{
    checkPilotHole(solid, wall, axis, *surfaceOf(solid.mesh), topVerticesOf(solid));
}

void checkPilotHoles(const BendingTemplate& made, const std::vector<PlateGeometry>& built)
{
    const auto model = surfaceOf(made.solid.mesh);
    const std::set<std::uint32_t> topVertices = topVerticesOf(made.solid);
    std::size_t rings = 0;
    for (std::size_t number : made.plates) {
        const Implant& implant = *built[number - 1].implant;
        for (std::size_t i = 0; i < implant.rings.size(); ++i) {
            CAPTURE(number);
            CAPTURE(i);
            const auto wall = std::find_if(
                made.solid.pilotHoles.begin(), made.solid.pilotHoles.end(),
                [&](const PilotHoleWall& w) { return w.hole.plate == number && w.hole.hole == i + 1; });
            REQUIRE(wall != made.solid.pilotHoles.end());
            const ImplantRing& ring = implant.rings[i];
            checkPilotHole(made.solid, *wall, {ring.centre, ring.screwAxis}, *model, topVertices);
            ++rings;
        }
    }
    CHECK(made.solid.pilotHoles.size() == rings);
}

} // namespace platefit::test
