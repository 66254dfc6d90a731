// The implant builder on hand-made baselines (a plane, a convex and a concave
// circle) and on traced baselines over a sphere and a cylinder (the skull's are
// in plate_skull_test.cpp). Plates must be one closed outward shell with rings
// one pitch apart.
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/mesh_topology.h"
#include "planning/baseline_checks.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/implant.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::degreesBetween;

namespace {

Catalog builtinCatalog()
{
    Expected<Catalog> catalog = Catalog::builtin();
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    return std::move(*catalog);
}

// Samples every 1 mm along +X on the plane z = 0, normal +Z.
Baseline flatBaseline(float halfLength)
{
    Baseline baseline;
    for (float s = -std::floor(halfLength); s <= halfLength; s += 1.0f) {
        baseline.samples.push_back({{s, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, s});
    }
    return baseline;
}

// Samples every 1 mm (of arc) on the circle of radius r in the XZ plane; the
// normal points away from the centre (convex bone) or toward it (concave bone).
Baseline circleBaseline(float r, float halfLength, bool convex)
{
    Baseline baseline;
    for (float s = -std::floor(halfLength); s <= halfLength; s += 1.0f) {
        const glm::vec3 p = r * glm::vec3(std::sin(s / r), 0.0f, std::cos(s / r));
        baseline.samples.push_back({p, (convex ? 1.0f : -1.0f) * p / r, s});
    }
    return baseline;
}

// Area outside a disk of radius r of the strip |lateral| <= hw running from the
// disk's centre out to r: what a port's tab adds to a ring.
double tabArea(double r, double hw)
{
    return 2.0 * hw * r - (hw * std::sqrt(r * r - hw * hw) + r * r * std::asin(hw / r));
}

// The plate's volume from its dimensions: each ring a disk less its screw hole
// and 90 degree countersink cone, and bars of bar width from rim to rim.
double analyticVolume(const PlateSpec& plate)
{
    const double t = plate.thickness, r = 0.5 * plate.ringOuterDiameter, hw = 0.5 * plate.barWidth;
    const double rh = 0.5 * plate.holeDiameter, rc = 0.5 * plate.countersinkDiameter, depth = rc - rh;
    const double cone = M_PI * depth / 3.0 * (rh * rh + rh * rc + rc * rc);
    const double ring = M_PI * r * r * t - M_PI * rh * rh * (t - depth) - cone;
    double bars = 0.0;
    for (float pitch : plate.pitches) {
        bars += (2.0 * hw * (pitch - 2.0 * r) + 2.0 * tabArea(r, hw)) * t;
    }
    return plate.holes() * ring + bars;
}

Implant build(const Catalog& catalog, const PlateSpec& plate, const Baseline& baseline)
{
    Expected<Implant> implant = buildImplant(plate, catalog.rings(), baseline);
    REQUIRE_MESSAGE(implant.ok(), implant.error());
    return std::move(*implant);
}

void checkClosed(const Implant& implant)
{
    const ShellCheck check = checkShell(implant.shell);
    CHECK(check.boundaryEdges == 0);
    CHECK(check.nonManifoldEdges == 0);
    CHECK(check.misorientedEdges == 0);
    CHECK(check.closedOutward());
    CHECK(check.components == 1);
    // One handle per screw hole: V - E + F = 2 - 2 * holes.
    CHECK(check.eulerCharacteristic == 2 - 2 * static_cast<long>(implant.rings.size()));
    CHECK(implant.shell.normals.size() == implant.shell.positions.size());
}

float halfLengthOf(const PlateSpec& plate) { return 0.5f * plate.overallLength() + 1.0f; }

// Arc length along the baseline polyline between arc lengths a < b, summed
// from the sample positions (not from their s values).
float polylineLength(const Baseline& baseline, float a, float b)
{
    auto pointAt = [&](float s) {
        const auto& samples = baseline.samples;
        std::size_t k = 1;
        while (k + 1 < samples.size() && samples[k].s < s) {
            ++k;
        }
        const float u = (s - samples[k - 1].s) / (samples[k].s - samples[k - 1].s);
        return glm::mix(samples[k - 1].p, samples[k].p, u);
    };
    float length = 0.0f;
    glm::vec3 previous = pointAt(a);
    for (const BaselineSample& sample : baseline.samples) {
        if (sample.s > a && sample.s < b) {
            length += glm::distance(previous, sample.p);
            previous = sample.p;
        }
    }
    return length + glm::distance(previous, pointAt(b));
}

// Rings on the surface with its normal, one pitch apart along the baseline.
void checkOnSurface(const Surface& surface, const PlateSpec& plate, const Baseline& baseline,
                    const Implant& implant)
{
    for (std::size_t i = 0; i < implant.rings.size(); ++i) {
        const ImplantRing& ring = implant.rings[i];
        const auto nearest = surface.closestPoint(ring.centre, 1.0f);
        REQUIRE(nearest);
        CHECK(nearest->distance < 0.02f);
        CHECK(degreesBetween(ring.normal, nearest->normal) < 1.0f);
        CHECK(degreesBetween(ring.screwAxis, -ring.normal) < 0.01f);
        if (i > 0) {
            const float pitch = plate.pitches[i - 1];
            CHECK(std::abs(polylineLength(baseline, implant.rings[i - 1].s, ring.s) - pitch) < 0.05f);
            CHECK(glm::distance(ring.centre, implant.rings[i - 1].centre) < pitch + 0.05f);
        }
    }
}

// Traces a walk baseline on the surface and builds the plate on it, checking
// what every plate on every surface must satisfy.
Implant placeAndCheck(const Catalog& catalog, const Surface& surface, const PlateSpec& plate,
                      glm::vec3 centre, glm::vec3 normal, glm::vec3 direction)
{
    const Baseline baseline =
        test::trace(surface, centre, normal, direction, BaselineMethod::Walk, halfLengthOf(plate));
    REQUIRE_MESSAGE(baseline.complete(), baseline.problem);
    Expected<Implant> built = buildImplant(plate, catalog.rings(), baseline, surface);
    REQUIRE_MESSAGE(built.ok(), built.error());
    Implant implant = std::move(*built);
    checkClosed(implant);
    checkOnSurface(surface, plate, baseline, implant);
    return implant;
}

} // namespace

TEST_CASE("on a plane every plate is a closed shell of the analytic volume")
{
    const Catalog catalog = builtinCatalog();
    for (const PlateSpec& plate : catalog.plates()) {
        if (!plate.straight()) {
            continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
        }
        CAPTURE(plate.id);
        const Baseline baseline = flatBaseline(0.5f * plate.overallLength() + 1.0f);
        const Implant implant = build(catalog, plate, baseline);
        checkClosed(implant);
        CHECK(checkShell(implant.shell).volume == doctest::Approx(analyticVolume(plate)).epsilon(0.02));

        REQUIRE(implant.rings.size() == static_cast<std::size_t>(plate.holes()));
        const std::vector<float> offsets = plate.holeOffsets();
        for (std::size_t i = 0; i < implant.rings.size(); ++i) {
            const ImplantRing& ring = implant.rings[i];
            CHECK(glm::length(ring.centre - glm::vec3(offsets[i], 0, 0)) < 1e-4f);
            CHECK(degreesBetween(ring.normal, {0, 0, 1}) < 1.0f);
            CHECK(degreesBetween(ring.screwAxis, {0, 0, -1}) < 1.0f);
            CHECK(std::abs(ring.lift) < 1e-6f); // float rounding of the chain laid flat
            if (i > 0) {
                CHECK(glm::distance(ring.centre, implant.rings[i - 1].centre) ==
                      doctest::Approx(plate.pitches[i - 1]).epsilon(0.05 / plate.pitches[i - 1]));
            }
            // The screw hole is open: no vertex comes nearer the screw axis than its radius.
            for (const glm::vec3& p : implant.shell.positions) {
                CHECK(std::hypot(p.x - ring.centre.x, p.y - ring.centre.y) >
                      0.5f * plate.holeDiameter - 1e-4f);
            }
        }

        // Rings plus eight triangles per bridge segment, one segment between each
        // two of the bridge's frames (ports included): the shell is the bridges
        // the implant describes. Each bridge runs flat from port to port, its
        // frames no farther apart than the centreline's points (0.25 mm).
        std::size_t expected = 2 * catalog.rings().end.mesh.triangles.size() +
                               (plate.holes() - 2) * catalog.rings().middle.mesh.triangles.size();
        const float radius = 0.5f * plate.ringOuterDiameter;
        REQUIRE(implant.bridges.size() == offsets.size() - 1);
        for (std::size_t i = 0; i + 1 < offsets.size(); ++i) {
            const ImplantBridge& bridge = implant.bridges[i];
            expected += 8 * (bridge.frames.size() - 1);
            CHECK(bridge.frames.front().p.x == doctest::Approx(offsets[i] + radius));
            CHECK(bridge.frames.back().p.x == doctest::Approx(offsets[i + 1] - radius));
            for (std::size_t k = 1; k < bridge.frames.size(); ++k) {
                CHECK(glm::distance(bridge.frames[k].p, bridge.frames[k - 1].p) < 0.3f);
                CHECK(std::abs(bridge.frames[k].p.z) < 1e-5f);
                CHECK(degreesBetween(bridge.frames[k].n, {0, 0, 1}) < 1e-3f);
            }
        }
        CHECK(implant.shell.triangles.size() == expected);

        // Flat on the bone: the bottom at z = 0, the top at z = thickness, the
        // outline as long as the plate and as wide as a ring.
        const Box box = boundingBox(implant.shell);
        CHECK(box.min.z == doctest::Approx(0.0f));
        CHECK(box.max.z == doctest::Approx(plate.thickness));
        CHECK(box.size().x == doctest::Approx(plate.overallLength()).epsilon(1e-4));
        CHECK(box.size().y == doctest::Approx(plate.ringOuterDiameter).epsilon(1e-3));
        for (std::size_t t = 0; t < implant.shell.triangles.size(); ++t) {
            const glm::vec3 n = triangleAreaNormal(implant.shell, t);
            const float z = implant.shell.positions[implant.shell.triangles[t].x].z;
            if (std::abs(n.z) > 0.999f * glm::length(n)) {
                CHECK(std::abs(z - (n.z > 0.0f ? plate.thickness : 0.0f)) < 1e-5f);
            }
        }
    }
}

TEST_CASE("on a circle of r = 50 mm the rings sit on the arc one pitch apart")
{
    const Catalog catalog = builtinCatalog();
    const float r = 50.0f;
    for (const PlateSpec& plate : catalog.plates()) {
        if (!plate.straight()) {
            continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
        }
        CAPTURE(plate.id);
        const Implant implant =
            build(catalog, plate, circleBaseline(r, 0.5f * plate.overallLength() + 1.0f, true));
        checkClosed(implant);
        // Bending a plate this gently changes its volume by well under 10%.
        CHECK(checkShell(implant.shell).volume == doctest::Approx(analyticVolume(plate)).epsilon(0.1));
        for (std::size_t i = 0; i < implant.rings.size(); ++i) {
            const ImplantRing& ring = implant.rings[i];
            CHECK(glm::length(ring.centre) == doctest::Approx(r).epsilon(1e-5));
            CHECK(std::abs(ring.centre.y) < 1e-5f);
            CHECK(degreesBetween(ring.normal, ring.centre) < 1.0f);
            CHECK(degreesBetween(ring.screwAxis, -ring.centre) < 1.0f);
            if (i > 0) {
                const float pitch = plate.pitches[i - 1];
                const float chord = 2.0f * r * std::sin(pitch / (2.0f * r));
                CHECK(std::abs(glm::distance(ring.centre, implant.rings[i - 1].centre) - chord) < 0.05f);
            }
        }
        // Taking the circle as the section of a cylinder about Y, the plate lies
        // on it, not in it and not above it: bridges sit on the baseline (the
        // chords of its 1 mm samples, which sag 1/(8 r)), flat rings touch at
        // their centres and rise a little toward their rims.
        float nearest = 1e9f, farthest = 0.0f;
        for (const glm::vec3& p : implant.shell.positions) {
            nearest = std::min(nearest, std::hypot(p.x, p.z));
            farthest = std::max(farthest, std::hypot(p.x, p.z));
        }
        CHECK(nearest > r - 1.0f / (8.0f * r) - 1e-4f);
        CHECK(nearest < r + 1e-4f);
        CHECK(farthest < r + plate.thickness + 0.1f);
    }
}

TEST_CASE("inside a concave circle the plate is still one closed shell")
{
    const Catalog catalog = builtinCatalog();
    const PlateSpec& plate = *catalog.find("M-4322");
    const Implant implant =
        build(catalog, plate, circleBaseline(30.0f, 0.5f * plate.overallLength() + 1.0f, false));
    checkClosed(implant);
    for (std::size_t i = 1; i < implant.rings.size(); ++i) {
        const float chord = 2.0f * 30.0f * std::sin(6.0f / 60.0f);
        CHECK(std::abs(glm::distance(implant.rings[i].centre, implant.rings[i - 1].centre) - chord) < 0.05f);
        CHECK(degreesBetween(implant.rings[i].normal, -implant.rings[i].centre) < 1.0f);
    }
}

TEST_CASE("a baseline that is incomplete or too short is refused with the reason")
{
    const Catalog catalog = builtinCatalog();
    const PlateSpec& plate = *catalog.find("M-4322");
    Baseline ended = flatBaseline(10.0f);
    ended.end = SurfaceEnd{1, 10.0f};
    ended.problem = "surface ends 10.0 mm from the centre toward +D";
    Expected<Implant> incomplete = buildImplant(plate, catalog.rings(), ended);
    REQUIRE_FALSE(incomplete.ok());
    CHECK(incomplete.error().find("surface ends 10.0 mm") != std::string::npos);

    Expected<Implant> shorter = buildImplant(plate, catalog.rings(), flatBaseline(12.0f));
    REQUIRE_FALSE(shorter.ok());
    CHECK_MESSAGE(shorter.error().find("shorter") != std::string::npos, shorter.error());

    CHECK_FALSE(buildImplant(plate, catalog.rings(), Baseline{}).ok());

    PlateSpec thick = plate;
    thick.thickness = 2.0f;
    Expected<Implant> mismatch = buildImplant(thick, catalog.rings(), flatBaseline(20.0f));
    REQUIRE_FALSE(mismatch.ok());
    CHECK_MESSAGE(mismatch.error().find("ring elements") != std::string::npos, mismatch.error());
}

TEST_CASE("on a traced sphere of r = 50 mm the rings are one great-circle pitch apart")
{
    const Catalog catalog = builtinCatalog();
    const float r = 50.0f;
    const auto sphere = test::surfaceOf(test::sphereMesh(r));
    const glm::vec3 centre = r * glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f));
    const glm::vec3 normal = glm::normalize(centre);
    for (const PlateSpec& plate : catalog.plates()) {
        if (!plate.straight()) {
            continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
        }
        CAPTURE(plate.id);
        const glm::vec3 direction = directionFromAngle(normal, 30.0f);
        const Implant implant = placeAndCheck(catalog, *sphere, plate, centre, normal, direction);
        const glm::vec3 greatCircleAxis = glm::normalize(glm::cross(centre, direction));
        for (std::size_t i = 0; i < implant.rings.size(); ++i) {
            const ImplantRing& ring = implant.rings[i];
            CHECK(glm::length(ring.centre) == doctest::Approx(r).epsilon(1e-3));
            CHECK(degreesBetween(ring.normal, ring.centre) < 1.0f);
            CHECK(std::abs(glm::dot(ring.centre, greatCircleAxis)) < 0.1f);
            if (i > 0) {
                const float arc = r * glm::radians(degreesBetween(ring.centre, implant.rings[i - 1].centre));
                CHECK(std::abs(arc - plate.pitches[i - 1]) < 0.05f);
            }
        }
    }
}

TEST_CASE("on a traced cylinder of r = 30 mm: a straight plate along the axis, a bent one across")
{
    const Catalog catalog = builtinCatalog();
    const float r = 30.0f;
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0.0f, 0.0f, 1.0f}, r, 120.0f));
    const glm::vec3 centre(r, 0.0f, 0.0f), normal(1.0f, 0.0f, 0.0f);
    const PlateSpec& plate = *catalog.find("M-4322");

    const Implant straight = placeAndCheck(catalog, *cylinder, plate, centre, normal, {0.0f, 0.0f, 1.0f});
    const std::vector<float> offsets = plate.holeOffsets();
    for (std::size_t i = 0; i < straight.rings.size(); ++i) {
        CHECK(glm::distance(straight.rings[i].centre, glm::vec3(r, 0.0f, offsets[i])) < 0.05f);
        CHECK(degreesBetween(straight.rings[i].normal, normal) < 1.0f);
    }

    const Implant bent = placeAndCheck(catalog, *cylinder, plate, centre, normal, {0.0f, 1.0f, 0.0f});
    for (std::size_t i = 0; i < bent.rings.size(); ++i) {
        const glm::vec3 c = bent.rings[i].centre;
        CHECK(std::hypot(c.x, c.y) == doctest::Approx(r).epsilon(1e-3));
        CHECK(std::abs(c.z) < 0.05f);
        CHECK(degreesBetween(bent.rings[i].normal, {c.x, c.y, 0.0f}) < 1.0f);
        if (i > 0) {
            const glm::vec3 b = bent.rings[i - 1].centre;
            const float arc = r * glm::radians(degreesBetween({c.x, c.y, 0.0f}, {b.x, b.y, 0.0f}));
            CHECK(std::abs(arc - plate.pitches[i - 1]) < 0.05f);
        }
    }
}
