// Shared steps of the bending template tests (see template_checks.h).
#include "planning/template_checks.h"

#include <doctest/doctest.h>

#include <set>

#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"

namespace platefit::test {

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

void checkRingsStandOffByTheirGap(const TriMesh& shell, const PlateGeometry& plate)
{
    REQUIRE(plate.implant);
    REQUIRE(plate.fit);
    const auto model = surfaceOf(shell);
    for (std::size_t i = 0; i < plate.implant->rings.size(); ++i) {
        CAPTURE(i);
        const ImplantRing& ring = plate.implant->rings[i];
        const auto hit = model->pick({ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 20.0f});
        REQUIRE(hit);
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

void checkPilotHole(const TemplateSolid& solid, const PilotHoleWall& wall, const ImplantRing& ring,
                    const Surface& model)
{
    std::set<std::uint32_t> corners;
    for (std::size_t t = wall.first; t < wall.end; ++t) {
        for (int i = 0; i < 3; ++i) {
            corners.insert(solid.mesh.triangles[t][i]);
        }
    }
    std::vector<glm::vec3> onTop, onBase, all;
    for (std::uint32_t v : corners) {
        const glm::vec3 p = solid.mesh.positions[v];
        (std::abs(glm::dot(p, solid.up) - solid.baseLevel) < 1e-3f ? onBase : onTop).push_back(p);
        all.push_back(p);
    }
    CHECK(onTop.size() >= 16);
    REQUIRE(onTop.size() == onBase.size());
    const glm::dvec3 axis = glm::normalize(centroid(onBase) - centroid(onTop));
    CHECK(degreesBetween(glm::vec3(axis), ring.screwAxis) < 0.5f);

    const glm::dvec3 e1 =
        glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 e2 = glm::cross(axis, e1);
    const glm::dvec3 origin = centroid(onTop);
    std::vector<glm::dvec2> across;
    for (const glm::vec3& p : all) {
        across.push_back({glm::dot(glm::dvec3(p) - origin, e1), glm::dot(glm::dvec3(p) - origin, e2)});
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

    CHECK_FALSE(model.pick({ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 200.0f}));
    CHECK(
        model.pick({ring.centre - 0.5f * ring.screwAxis + 1.0f * glm::vec3(e1), ring.screwAxis, 0.0f, 5.0f}));
}

} // namespace

void checkPilotHoles(const BendingTemplate& made, const std::vector<PlateGeometry>& built)
{
    const auto model = surfaceOf(made.solid.mesh);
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
            checkPilotHole(made.solid, *wall, implant.rings[i], *model);
            ++rings;
        }
    }
    CHECK(made.solid.pilotHoles.size() == rings);
}

} // namespace platefit::test
