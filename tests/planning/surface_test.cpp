// Tests of the synthetic surfaces (the shapes every room tests against) and of
// Surface: picks, casts and closest points against analytic answers.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "mesh/mesh_topology.h"
#include "planning/bone/surface.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr double kPi = 3.14159265358979;

// Every triangle's plane passes no nearer to the origin than this.
float nearestFacetPlane(const TriMesh& mesh)
{
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 n = glm::normalize(triangleAreaNormal(mesh, t));
        nearest = std::min(nearest, glm::dot(n, mesh.positions[mesh.triangles[t].x]));
    }
    return nearest;
}

std::shared_ptr<const Surface> buildSurface(TriMesh mesh)
{
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(mesh)));
    REQUIRE_MESSAGE(surface.ok(), (surface.ok() ? "" : surface.error()));
    return *surface;
}

glm::vec3 randomUnit(std::mt19937& random)
{
    std::normal_distribution<float> gauss;
    return glm::normalize(glm::vec3(gauss(random), gauss(random), gauss(random)));
}

float degreesBetween(const glm::vec3& a, const glm::vec3& b)
{
    return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f)));
}

// The sphere's facets lie between r - depth and r.
constexpr float kSphereDepth = 0.005f;

// Checks of one pick and one closest-point query on the r = 50 sphere, against the
// analytic sphere; returns how many failed (so threads can count without doctest).
int sphereQueryFailures(const Surface& sphere, const glm::vec3& direction)
{
    int failures = 0;
    const auto hit = sphere.pick({200.0f * direction, -direction});
    if (!hit ||
        std::abs(glm::length(hit->point) - (50.0f - 0.5f * kSphereDepth)) > 0.5f * kSphereDepth + 1e-4f ||
        degreesBetween(hit->normal, direction) > 0.1f ||
        std::abs(hit->distance - (200.0f - glm::length(hit->point))) > 1e-3f) {
        ++failures;
    }
    for (const float radius : {60.0f, 45.0f}) {
        const auto closest = sphere.closestPoint(radius * direction);
        if (!closest ||
            std::abs(glm::length(closest->point) - (50.0f - 0.5f * kSphereDepth)) >
                0.5f * kSphereDepth + 1e-4f ||
            // The foot on a facet leans off the radial line by at most the facet's tilt.
            degreesBetween(closest->point, direction) > 0.2f ||
            degreesBetween(closest->normal, direction) > 1.0f ||
            std::abs(closest->distance - std::abs(radius - 50.0f)) > kSphereDepth + 1e-4f) {
            ++failures;
        }
    }
    return failures;
}

} // namespace

TEST_CASE("synthetic sphere: closed, outward, vertices on r, facets within 0.005 mm")
{
    const TriMesh mesh = test::sphereMesh();
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 1);
    CHECK(shell.eulerCharacteristic == 2);
    CHECK(mesh.triangles.size() == 81920);
    for (const auto& p : mesh.positions) {
        REQUIRE(glm::length(p) == doctest::Approx(50.0f).epsilon(1e-5));
    }
    CHECK(nearestFacetPlane(mesh) > 50.0f - 0.005f);
    CHECK(shell.volume == doctest::Approx(4.0 / 3.0 * kPi * 50.0 * 50.0 * 50.0).epsilon(1e-3));
    for (std::size_t i = 0; i < mesh.positions.size(); i += 97) {
        CHECK(glm::dot(mesh.normals[i], glm::normalize(mesh.positions[i])) > 0.9999f);
    }
}

TEST_CASE("synthetic cylinder: closed, outward, along any axis")
{
    const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f));
    const TriMesh mesh = test::cylinderMesh(axis, 30.0f, 120.0f, 256);
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.eulerCharacteristic == 2);
    const double area = 256 * 0.5 * 30.0 * 30.0 * std::sin(2.0 * kPi / 256);
    CHECK(shell.volume == doctest::Approx(area * 120.0).epsilon(1e-4));
    int sideVertices = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        const glm::vec3 radial = p - glm::dot(p, axis) * axis;
        if (std::abs(std::abs(glm::dot(p, axis)) - 60.0f) > 0.5f) {
            ++sideVertices;
            REQUIRE(glm::length(radial) == doctest::Approx(30.0f).epsilon(1e-5));
            REQUIRE(glm::dot(mesh.normals[i], glm::normalize(radial)) > 0.9999f);
        }
    }
    CHECK(sideVertices > 0);
}

TEST_CASE("synthetic box edge and grid box: closed, outward, analytic volume")
{
    const ShellCheck edge = checkShell(test::boxEdgeMesh());
    CHECK(edge.closedOutward());
    CHECK(edge.components == 1);
    CHECK(edge.volume == doctest::Approx(60.0 * 60.0 * 40.0).epsilon(1e-5));
    const ShellCheck box = checkShell(test::gridBoxMesh({1, 2, 3}, {4, 8, 9}, 0.5f));
    CHECK(box.closedOutward());
    CHECK(box.volume == doctest::Approx(3.0 * 6.0 * 6.0).epsilon(1e-5));
}

TEST_CASE("synthetic open sheets: consistent, one component, normals as documented")
{
    struct Sheet {
        const char* name;
        TriMesh mesh;
        int holes; // boundary loops beyond the outer one
    };
    Sheet sheets[] = {{"plane", test::planeMesh(), 0},
                      {"plane with hole", test::planeWithHoleMesh(), 1},
                      {"sine wave", test::sineWaveMesh(), 0},
                      {"concave corner", test::concaveCornerMesh(), 0}};
    for (const auto& sheet : sheets) {
        CAPTURE(sheet.name);
        const ShellCheck shell = checkShell(sheet.mesh);
        CHECK(shell.boundaryEdges > 0);
        CHECK(shell.nonManifoldEdges == 0);
        CHECK(shell.misorientedEdges == 0);
        CHECK(shell.components == 1);
        CHECK(shell.eulerCharacteristic == 1 - sheet.holes); // a disc, or an annulus
    }
    const TriMesh plane = test::planeMesh(100.0f, 1.0f);
    CHECK(plane.triangles.size() == 2 * 100 * 100);
    for (const auto& n : plane.normals) {
        REQUIRE(n.z == doctest::Approx(1.0f));
    }
    const TriMesh holed = test::planeWithHoleMesh(100.0f, 5.0f, 1.0f);
    CHECK(holed.triangles.size() == 2 * (100 * 100 - 10 * 10));
    const TriMesh corner = test::concaveCornerMesh();
    for (std::size_t i = 0; i < corner.positions.size(); ++i) {
        const glm::vec3 p = corner.positions[i];
        if (p.x < -1.5f) {
            REQUIRE(corner.normals[i].z == doctest::Approx(1.0f));
        } else if (p.z > 1.5f) {
            REQUIRE(corner.normals[i].x == doctest::Approx(-1.0f));
        }
    }
    const TriMesh sine = test::sineWaveMesh(5.0f, 40.0f, 100.0f, 0.5f);
    for (std::size_t i = 0; i < sine.positions.size(); i += 37) {
        const glm::vec3 p = sine.positions[i];
        REQUIRE(p.z == doctest::Approx(5.0 * std::sin(2.0 * kPi * p.x / 40.0)).epsilon(1e-4));
        CHECK(sine.normals[i].z > 0.0f);
    }
}

TEST_CASE("Surface::build refuses meshes it cannot hold")
{
    const auto none = Surface::build(std::make_shared<const TriMesh>());
    REQUIRE_FALSE(none.ok());
    CHECK(none.error().find("no triangles") != std::string::npos);
    CHECK_FALSE(Surface::build(nullptr).ok());

    TriMesh broken = test::planeMesh(10.0f, 1.0f);
    broken.triangles.push_back({0, 1, std::uint32_t(broken.positions.size())});
    const auto outOfRange = Surface::build(std::make_shared<const TriMesh>(broken));
    REQUIRE_FALSE(outOfRange.ok());
    CHECK(outOfRange.error().find("refers to vertex") != std::string::npos);

    TriMesh nan = test::planeMesh(10.0f, 1.0f);
    nan.positions[3].y = std::numeric_limits<float>::quiet_NaN();
    CHECK_FALSE(Surface::build(std::make_shared<const TriMesh>(nan)).ok());
}

TEST_CASE("Surface computes missing normals and reports its bounds")
{
    TriMesh plane = test::planeMesh(20.0f, 2.0f);
    plane.normals.clear();
    const auto surface = buildSurface(plane);
    CHECK(surface->mesh().normals.size() == surface->mesh().positions.size());
    CHECK(surface->bounds().min.x == doctest::Approx(-10.0f));
    CHECK(surface->bounds().max.y == doctest::Approx(10.0f));
    CHECK(surface->faceNormal(0).z == doctest::Approx(1.0f));
    CHECK(surface->interpolatedNormal(5, 0.2f, 0.3f).z == doctest::Approx(1.0f));
}

TEST_CASE("pick: first hit, interpolated normal, misses and ray limits")
{
    const auto plane = buildSurface(test::planeMesh(100.0f, 1.0f));
    const auto hit = plane->pick({{3.3f, -7.1f, 10.0f}, {0.0f, 0.0f, -2.0f}});
    REQUIRE(hit);
    CHECK(hit->point.x == doctest::Approx(3.3f));
    CHECK(hit->point.y == doctest::Approx(-7.1f));
    CHECK(hit->point.z == doctest::Approx(0.0f).epsilon(1e-6));
    CHECK(hit->distance == doctest::Approx(5.0f)); // in units of |direction| = 2
    CHECK(hit->normal.z == doctest::Approx(1.0f));
    const glm::vec3 a = plane->mesh().positions[plane->mesh().triangles[hit->triangle].x];
    CHECK(std::abs(a.x - 3.3f) <= 1.0f);
    CHECK(std::abs(a.y + 7.1f) <= 1.0f);
    CHECK_FALSE(plane->pick({{60.0f, 0.0f, 10.0f}, {0.0f, 0.0f, -1.0f}}));            // beside the plane
    CHECK_FALSE(plane->pick({{0.0f, 0.0f, 10.0f}, {0.0f, 0.0f, 1.0f}}));              // away from it
    CHECK_FALSE(plane->pick({{0.0f, 0.0f, 10.0f}, {0.0f, 0.0f, -1.0f}, 0.0f, 9.0f})); // too short

    // Grid lines and vertices are no gaps for the ray.
    for (float x = -3.0f; x <= 3.0f; x += 0.5f) {
        CHECK(plane->pick({{x, 2.0f, 10.0f}, {0.0f, 0.0f, -1.0f}}));
    }

    const auto box = buildSurface(test::boxEdgeMesh());
    const auto top = box->pick({{-10.0f, 0.0f, 50.0f}, {0.0f, 0.0f, -1.0f}});
    REQUIRE(top);
    CHECK(top->point.z == doctest::Approx(0.0f).epsilon(1e-6)); // the first hit, not the bottom
    CHECK(top->normal.z == doctest::Approx(1.0f));
}

TEST_CASE("closestPoint: the analytic nearest point of a box, within the radius only")
{
    const glm::vec3 lo{-60.0f, -30.0f, -40.0f}, hi{0.0f, 30.0f, 0.0f};
    const auto box = buildSurface(test::boxEdgeMesh());
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(-80.0f, 20.0f);
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 p{coordinate(random), coordinate(random), coordinate(random)};
        const glm::vec3 outside = glm::clamp(p, lo, hi);
        if (outside == p) {
            continue; // inside: the nearest face is what the answer depends on, tested below
        }
        const auto hit = box->closestPoint(p);
        REQUIRE(hit);
        const float distance = glm::length(p - outside);
        CHECK(hit->distance == doctest::Approx(distance).epsilon(1e-5));
        // Along an edge the distance is flat to second order, so float rounding
        // lets the foot slide by about distance * 8e-4.
        CHECK(glm::length(hit->point - outside) < 1e-4f + 1e-3f * distance);
    }
    const auto inside = box->closestPoint({-20.0f, 5.0f, -3.0f});
    REQUIRE(inside);
    CHECK(glm::length(inside->point - glm::vec3(-20.0f, 5.0f, 0.0f)) < 1e-4f);
    CHECK(inside->normal.z == doctest::Approx(1.0f));

    CHECK_FALSE(box->closestPoint({-20.0f, 5.0f, 3.0f}, 2.9f));
    const auto near = box->closestPoint({-20.0f, 5.0f, 3.0f}, 3.1f);
    REQUIRE(near);
    CHECK(near->distance == doctest::Approx(3.0f));

    const auto plane = buildSurface(test::planeMesh(100.0f, 1.0f));
    const auto beyond = plane->closestPoint({53.0f, 10.0f, 4.0f});
    REQUIRE(beyond);
    CHECK(glm::length(beyond->point - glm::vec3(50.0f, 10.0f, 0.0f)) < 1e-4f);
    CHECK(beyond->distance == doctest::Approx(5.0f));
}

TEST_CASE("sphere: picks and closest points match the analytic sphere")
{
    const auto sphere = buildSurface(test::sphereMesh());
    std::mt19937 random(11);
    int failures = 0;
    for (int i = 0; i < 300; ++i) {
        failures += sphereQueryFailures(*sphere, randomUnit(random));
    }
    CHECK(failures == 0);
}

TEST_CASE("a large sphere (built at a lower BVH quality) answers like the analytic sphere")
{
    // 7 subdivisions: 327,680 triangles, above the size where the build trades
    // query speed for build time; its facets are shallower than the 6-subdivision sphere's.
    TriMesh mesh = test::sphereMesh(50.0f, 7);
    REQUIRE(mesh.triangles.size() == 327680);
    const auto sphere = buildSurface(std::move(mesh));
    std::mt19937 random(12);
    int failures = 0;
    for (int i = 0; i < 300; ++i) {
        failures += sphereQueryFailures(*sphere, randomUnit(random));
    }
    CHECK(failures == 0);
}

TEST_CASE("queries from several threads at once give the single-threaded answers")
{
    const auto sphere = buildSurface(test::sphereMesh());
    std::atomic<int> failures{0}, queries{0};
    std::vector<std::thread> threads;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        threads.emplace_back([&, seed] {
            std::mt19937 random(seed);
            for (int i = 0; i < 1500; ++i) {
                failures += sphereQueryFailures(*sphere, randomUnit(random));
                ++queries;
            }
        });
    }
    for (auto& t : threads) {
        t.join();
    }
    CHECK(queries == 6000);
    CHECK(failures == 0);
}
