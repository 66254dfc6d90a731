// Tests of the baseline against analytic shapes: samples on the surface, evenly
// spaced in arc length, normals, edges, corners, holes, angle conventions and
// carrying the direction to a new centre.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/limits.h"
#include "planning/baseline_checks.h"
#include "planning/plate/plate_path.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using namespace platefit::test;

TEST_CASE("angle conventions: 0 deg is N x Z (X when N is parallel to Z), counter-clockwise about N")
{
    const glm::vec3 z{0, 0, 1};
    CHECK(glm::distance(directionFromAngle(z, 0.0f), glm::vec3(1, 0, 0)) < 1e-6f);
    CHECK(glm::distance(directionFromAngle(z, 90.0f), glm::vec3(0, 1, 0)) < 1e-6f);
    CHECK(glm::distance(directionFromAngle(-z, 0.0f), glm::vec3(1, 0, 0)) < 1e-6f);
    CHECK(glm::distance(directionFromAngle(-z, 90.0f), glm::vec3(0, -1, 0)) < 1e-6f);
    CHECK(glm::distance(directionFromAngle({1, 0, 0}, 0.0f), glm::vec3(0, -1, 0)) < 1e-6f);
    CHECK(glm::distance(directionFromAngle({1, 0, 0}, 90.0f), glm::vec3(0, 0, -1)) < 1e-6f);
    const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 1));
    CHECK(glm::distance(directionFromAngle(n, 0.0f), glm::normalize(glm::vec3(1, -1, 0))) < 1e-6f);
    for (float degrees = 0.0f; degrees < 360.0f; degrees += 15.0f) {
        const glm::vec3 d = directionFromAngle(n, degrees);
        CHECK(std::abs(glm::dot(d, n)) < 1e-6f);
        CHECK(glm::length(d) == doctest::Approx(1.0f));
        CHECK(angleOfDirection(n, d) == doctest::Approx(degrees).epsilon(1e-4));
        // Counter-clockwise: a small positive turn moves toward N x D.
        const glm::vec3 next = directionFromAngle(n, degrees + 1.0f);
        CHECK(glm::dot(next - d, glm::cross(n, d)) > 0.0f);
    }
    CHECK(methodName(BaselineMethod::Walk) == std::string("walk"));
    CHECK(parseMethod("cascade") == BaselineMethod::Cascade);
    CHECK(parseMethod(methodName(BaselineMethod::Walk)) == BaselineMethod::Walk);
    CHECK_FALSE(parseMethod("bogus"));
}

TEST_CASE("plane: a straight line of samples with the plane's normal, for both methods")
{
    const auto plane = surfaceOf(planeMesh());
    const glm::vec3 centre{2.3f, -1.7f, 0.0f};
    const glm::vec3 d = directionFromAngle({0, 0, 1}, 30.0f);
    for (const auto method : {BaselineMethod::Walk, BaselineMethod::Cascade}) {
        CAPTURE(methodName(method));
        const Baseline baseline = trace(*plane, centre, {0, 0, 1}, d, method);
        CHECK(baseline.complete());
        checkWellFormed(*plane, baseline);
        CHECK(baseline.samples.size() == 39); // s = -19 ... 19
        for (const auto& sample : baseline.samples) {
            CHECK(glm::distance(sample.p, centre + sample.s * d) < 1e-3f);
            CHECK(degreesBetween(sample.n, {0, 0, 1}) < 1.0f);
        }
    }
}

TEST_CASE("sphere: samples on the great circle, arc between samples equals the spacing")
{
    const auto sphere = surfaceOf(sphereMesh());
    std::mt19937 random(3);
    std::normal_distribution<float> gauss;
    for (int trial = 0; trial < 8; ++trial) {
        const glm::vec3 up = glm::normalize(glm::vec3(gauss(random), gauss(random), gauss(random)));
        const auto placement =
            placeOnSurface(*sphere, 51.0f * up, directionFromAngle(up, 40.0f * float(trial)));
        REQUIRE(placement.ok());
        for (const auto method : {BaselineMethod::Walk, BaselineMethod::Cascade}) {
            CAPTURE(methodName(method));
            const Baseline baseline =
                trace(*sphere, placement->centre, placement->normal, placement->direction, method);
            CHECK(baseline.complete());
            checkWellFormed(*sphere, baseline);
            const glm::vec3 c = placement->centre;
            const glm::vec3 planeNormal = glm::normalize(glm::cross(c, placement->direction));
            for (std::size_t i = 0; i < baseline.samples.size(); ++i) {
                const BaselineSample& sample = baseline.samples[i];
                CHECK(glm::length(sample.p) == doctest::Approx(50.0f).epsilon(0.01 / 50.0));
                CHECK(std::abs(glm::dot(sample.p, planeNormal)) < 0.05f);
                CHECK(degreesBetween(sample.n, sample.p) < 1.0f);
                const float arcFromCentre = 50.0f * glm::radians(degreesBetween(c, sample.p));
                CHECK(arcFromCentre == doctest::Approx(std::abs(sample.s)).epsilon(0.05 / 18.0));
                if (i > 0) {
                    const float arc =
                        50.0f * glm::radians(degreesBetween(baseline.samples[i - 1].p, sample.p));
                    CHECK(arc == doctest::Approx(1.0f).epsilon(0.05));
                }
            }
        }
    }
}

TEST_CASE("cylinder: a circle across the axis and a straight line along it")
{
    const auto cylinder = surfaceOf(cylinderMesh({0, 0, 1}, 30.0f, 120.0f));
    const glm::vec3 centre{30.0f, 0.0f, 5.0f}, normal{1, 0, 0};
    const Baseline across = trace(*cylinder, centre, normal, directionFromAngle(normal, 0.0f));
    CHECK(across.complete());
    checkWellFormed(*cylinder, across);
    for (const auto& sample : across.samples) {
        const glm::vec3 radial{sample.p.x, sample.p.y, 0.0f};
        CHECK(glm::length(radial) == doctest::Approx(30.0f).epsilon(0.01 / 30.0));
        CHECK(sample.p.z == doctest::Approx(5.0f).epsilon(1e-3));
        CHECK(30.0f * glm::radians(degreesBetween(radial, normal)) ==
              doctest::Approx(std::abs(sample.s)).epsilon(0.003));
        CHECK(degreesBetween(sample.n, radial) < 1.0f);
    }
    const glm::vec3 axisDirection = directionFromAngle(normal, 90.0f);
    CHECK(glm::distance(axisDirection, glm::vec3(0, 0, -1)) < 1e-6f);
    const Baseline along = trace(*cylinder, centre, normal, axisDirection);
    CHECK(along.complete());
    checkWellFormed(*cylinder, along);
    for (const auto& sample : along.samples) {
        CHECK(glm::distance(sample.p, centre + sample.s * axisDirection) < 0.01f);
        CHECK(degreesBetween(sample.n, normal) < 1.0f);
    }
}

TEST_CASE("sine wave: arc length matches the integral along the curve")
{
    const float amplitude = 5.0f, wavelength = 40.0f, k = 2.0f * 3.14159265f / wavelength;
    const auto sine = surfaceOf(sineWaveMesh(amplitude, wavelength));
    const auto placement = placeOnSurface(*sine, {3.0f, 0.0f, 10.0f}, {1, 0, 0});
    REQUIRE(placement.ok());
    const Baseline baseline = trace(*sine, placement->centre, placement->normal, placement->direction);
    CHECK(baseline.complete());
    checkWellFormed(*sine, baseline);
    const float x0 = placement->centre.x;
    for (const auto& sample : baseline.samples) {
        CHECK(std::abs(sample.p.y) < 0.01f);
        CHECK(sample.p.z == doctest::Approx(amplitude * std::sin(k * sample.p.x)).epsilon(0.002));
        // Arc length of z = A sin(kx) from x0 to x, by the midpoint rule.
        const int steps = 2000;
        const float dx = (sample.p.x - x0) / float(steps);
        double arc = 0.0;
        for (int i = 0; i < steps; ++i) {
            const float slope = amplitude * k * std::cos(k * (x0 + (float(i) + 0.5f) * dx));
            arc += std::abs(dx) * std::sqrt(1.0 + double(slope) * slope);
        }
        CHECK(arc == doctest::Approx(std::abs(sample.s)).epsilon(0.05 / 18.0));
        const glm::vec3 analyticNormal =
            glm::normalize(glm::vec3(-amplitude * k * std::cos(k * sample.p.x), 0, 1));
        CHECK(degreesBetween(sample.n, analyticNormal) < 1.0f);
    }
}

TEST_CASE("box edge: walk goes over the 90 deg edge, cascade reports that it cannot")
{
    const auto box = surfaceOf(boxEdgeMesh());
    const glm::vec3 centre{-5.0f, 0.0f, 0.0f};
    const Baseline walk = trace(*box, centre, {0, 0, 1}, directionFromAngle({0, 0, 1}, 0.0f));
    CHECK(walk.complete());
    checkWellFormed(*box, walk);
    for (const auto& sample : walk.samples) {
        const glm::vec3 expected =
            sample.s <= 5.0f ? centre + glm::vec3(sample.s, 0, 0) : glm::vec3(0, 0, 5.0f - sample.s);
        CHECK(glm::distance(sample.p, expected) < 0.02f);
        if (sample.s < 3.5f) {
            CHECK(degreesBetween(sample.n, {0, 0, 1}) < 1.0f);
        } else if (sample.s > 6.5f) {
            CHECK(degreesBetween(sample.n, {1, 0, 0}) < 1.0f);
        }
    }
    const Baseline cascade = trace(*box, centre, {0, 0, 1}, {1, 0, 0}, BaselineMethod::Cascade);
    CHECK_FALSE(cascade.complete());
    CHECK(cascade.problem.find("cascade") != std::string::npos);
    CHECK(cascade.problem.find("toward +D") != std::string::npos);
    REQUIRE(cascade.end);
    CHECK(cascade.end->side == 1);
    // Rays are 1 mm apart; the one exactly over the edge may hit it or slip past.
    CHECK(cascade.end->distance >= 4.0f - 1e-3f);
    CHECK(cascade.end->distance <= 5.0f + 1e-3f);
    checkWellFormed(*box, cascade);
    CHECK(cascade.samples.front().s <= -kHalfLength); // the other side is fine
}

TEST_CASE("concave corner: walk turns from the floor up the wall")
{
    const auto corner = surfaceOf(concaveCornerMesh());
    const glm::vec3 centre{-5.0f, 0.0f, 0.0f};
    const Baseline walk = trace(*corner, centre, {0, 0, 1}, {1, 0, 0});
    CHECK(walk.complete());
    checkWellFormed(*corner, walk);
    for (const auto& sample : walk.samples) {
        const glm::vec3 expected =
            sample.s <= 5.0f ? centre + glm::vec3(sample.s, 0, 0) : glm::vec3(0, 0, sample.s - 5.0f);
        CHECK(glm::distance(sample.p, expected) < 0.02f);
        if (sample.s > 6.5f) {
            CHECK(degreesBetween(sample.n, {-1, 0, 0}) < 1.0f);
        }
    }
}

TEST_CASE("a hole or the mesh's edge is reported with its side and distance")
{
    const auto holed = surfaceOf(planeWithHoleMesh(100.0f, 5.0f, 1.0f));
    for (const int side : {1, -1}) {
        CAPTURE(side);
        // The rim is at x = -5 (side +1) or x = +5 (side -1): 7.3 mm from the centre.
        const glm::vec3 centre{-12.3f * float(side), 0.4f, 0.0f};
        const Baseline walk = trace(*holed, centre, {0, 0, 1}, {1, 0, 0});
        CHECK_FALSE(walk.complete());
        REQUIRE(walk.end);
        CHECK(walk.end->side == side);
        CHECK(walk.end->distance == doctest::Approx(7.3f).epsilon(0.05 / 7.3));
        CHECK(walk.problem ==
              std::string("surface ends 7.3 mm from the centre toward ") + (side > 0 ? "+D" : "-D"));
        checkWellFormed(*holed, walk);
        const BaselineSample& last = side > 0 ? walk.samples.back() : walk.samples.front();
        CHECK(std::abs(last.p.x + 5.0f * float(side)) < 0.01f); // the last sample is on the rim
        CHECK(std::abs(last.s) == doctest::Approx(7.3f).epsilon(0.01));

        const Baseline cascade = trace(*holed, centre, {0, 0, 1}, {1, 0, 0}, BaselineMethod::Cascade);
        CHECK_FALSE(cascade.complete());
        REQUIRE(cascade.end);
        CHECK(cascade.end->side == side);
        CHECK(cascade.end->distance <= 7.3f);
        CHECK(cascade.problem.find("misses") != std::string::npos);
    }
    const auto plane = surfaceOf(planeMesh(100.0f, 1.0f));
    const Baseline atEdge = trace(*plane, {40.0f, 3.0f, 0.0f}, {0, 0, 1}, {1, 0, 0});
    REQUIRE(atEdge.end);
    CHECK(atEdge.end->side == 1);
    CHECK(atEdge.end->distance == doctest::Approx(10.0f).epsilon(0.005));
    CHECK(atEdge.problem == "surface ends 10.0 mm from the centre toward +D");
}

TEST_CASE("walk never turns onto the far side of a thin wall")
{
    const auto wall = surfaceOf(gridBoxMesh({-30.0f, -30.0f, -0.3f}, {0.0f, 30.0f, 0.0f}, 1.0f));
    const Baseline walk = trace(*wall, {-5.0f, 0.0f, 0.0f}, {0, 0, 1}, {1, 0, 0});
    CHECK_FALSE(walk.complete());
    REQUIRE(walk.end);
    CHECK(walk.end->side == 1);
    CHECK(walk.end->distance == doctest::Approx(5.15f).epsilon(0.2 / 5.0));
    CHECK(walk.problem.find("folds away") != std::string::npos);
    for (const auto& sample : walk.samples) {
        CHECK(sample.n.z > 0.0f); // never on the underside
    }
}

TEST_CASE("the direction survives a move: re-projected, tangent, closest to the old one")
{
    const auto sphere = surfaceOf(sphereMesh());
    const glm::vec3 oldDirection = directionFromAngle(glm::normalize(glm::vec3(0.2f, 0.1f, 1.0f)), 25.0f);
    const glm::vec3 target = 55.0f * glm::normalize(glm::vec3(0.4f, -0.3f, 1.0f)); // off the surface
    const auto moved = placeOnSurface(*sphere, target, oldDirection);
    REQUIRE(moved.ok());
    CHECK(glm::length(moved->centre) == doctest::Approx(50.0f).epsilon(1e-4));
    CHECK(degreesBetween(moved->centre, target) < 0.2f);
    CHECK(degreesBetween(moved->normal, moved->centre) < 1.0f);
    CHECK(std::abs(glm::dot(moved->direction, moved->normal)) < 1e-5f);
    CHECK(glm::length(moved->direction) == doctest::Approx(1.0f));
    for (float degrees = 0.0f; degrees < 360.0f; degrees += 5.0f) {
        CHECK(glm::dot(directionFromAngle(moved->normal, degrees), oldDirection) <=
              glm::dot(moved->direction, oldDirection) + 1e-6f);
    }
    // An old direction along the new normal has no aim left: 0 deg is used.
    const glm::vec3 n{0, 0, 1};
    CHECK(glm::distance(reprojectDirection(n, n), directionFromAngle(n, 0.0f)) < 1e-6f);
    CHECK_FALSE(placeOnSurface(*sphere, {0.0f, 0.0f, 200.0f}, oldDirection).ok());
}

TEST_CASE("bad requests give a problem, not a crash")
{
    const auto plane = surfaceOf(planeMesh());
    BaselineRequest request;
    request.halfLength = 10.0f;
    request.accuracy = 0.0f;
    const Baseline zero = computeBaseline(*plane, request);
    CHECK_FALSE(zero.complete());
    REQUIRE(zero.samples.size() == 1);
    CHECK(zero.samples[0].s == 0.0f);
    request.accuracy = 1.0f;
    request.halfLength = std::nanf("");
    CHECK_FALSE(computeBaseline(*plane, request).complete());
    request.halfLength = 0.0f;
    const Baseline point = computeBaseline(*plane, request);
    CHECK(point.complete());
    CHECK(point.samples.size() == 1);
}

TEST_CASE("other accuracies: samples that far apart along the surface")
{
    const auto sphere = surfaceOf(sphereMesh());
    const auto centre = placeOnSurface(*sphere, {10.0f, -20.0f, 45.0f}, {1, 1, 0});
    REQUIRE(centre.ok());
    for (const float accuracy : {0.5f, 2.0f}) {
        CAPTURE(accuracy);
        BaselineRequest request;
        request.placement = *centre;
        request.halfLength = 11.5f; // M-4138
        request.accuracy = accuracy;
        const Baseline baseline = computeBaseline(*sphere, request);
        CHECK(baseline.complete());
        checkWellFormed(*sphere, baseline, accuracy, 0.05f, 11.5f);
        CHECK(baseline.samples.size() == 2 * std::size_t(std::ceil(11.5f / accuracy)) + 1);
    }
}

TEST_CASE("baselines traced from several threads at once equal the single-threaded one")
{
    const auto sphere = surfaceOf(sphereMesh());
    const auto centre = placeOnSurface(*sphere, {-20.0f, 30.0f, 33.0f}, {0, 0, 1});
    REQUIRE(centre.ok());
    BaselineRequest request;
    request.placement = *centre;
    request.halfLength = kHalfLength;
    const Baseline reference = computeBaseline(*sphere, request);
    REQUIRE(reference.complete());
    std::vector<int> differing(4, 0);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < differing.size(); ++t) {
        threads.emplace_back([&, t] {
            for (int run = 0; run < 50; ++run) {
                const Baseline again = computeBaseline(*sphere, request);
                bool same = again.samples.size() == reference.samples.size();
                for (std::size_t i = 0; same && i < again.samples.size(); ++i) {
                    same = again.samples[i].p == reference.samples[i].p &&
                           again.samples[i].s == reference.samples[i].s;
                }
                differing[t] += !same;
            }
        });
    }
    for (auto& thread : threads) {
        thread.join();
    }
    CHECK(differing == std::vector<int>(4, 0));
}

TEST_CASE("an accuracy no check let through still ends: every loop of the trace is bounded")
{
    // computeBaseline is called here without the plan's and the CLI's range
    // checks (0.1 to 5 mm): its loops must end on their own, and no count may
    // wrap (1e-9 mm over 19 mm is 1.9e10 steps, past an int).
    const auto plane = surfaceOf(planeMesh());
    for (const auto method : {BaselineMethod::Walk, BaselineMethod::Cascade}) {
        CAPTURE(methodName(method));
        BaselineRequest request;
        request.placement = {{2.3f, -1.7f, 0.0f}, {0, 0, 1}, {1, 0, 0}};
        request.halfLength = 19.0f;
        request.accuracy = 1e-9f;
        request.method = method;
        const Baseline baseline = computeBaseline(*plane, request);
        CHECK_FALSE(baseline.complete());
        CHECK(baseline.samples.size() <= std::size_t(4 * limits::kMaxTraceSteps));
    }
}
