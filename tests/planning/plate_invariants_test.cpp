// The invariants of a physical plate, shown to fail when they should: plates
// built on a plane and a sphere hold them all; copies broken on purpose (a hole
// in the shell, a fold through a ring, a ring moved, a spike, a kinked or
// stretched bar) are each refused for that invariant, with the place named.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "mesh/mesh_topology.h"
#include "mesh/rigid_copies.h"
#include "planning/plate/plate_invariants.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::builtinCatalog;

namespace {

std::shared_ptr<const Surface> surfaceOf(TriMesh mesh)
{
    return Surface::build(std::make_shared<const TriMesh>(std::move(mesh))).value();
}

const Surface& plane()
{
    static const auto surface = surfaceOf(test::planeMesh(100.0f, 1.0f));
    return *surface;
}

const PlateSpec& spec(const char* article) { return *builtinCatalog().find(article); }

// The plate as the pipeline builds it on the plane z = 0, along +X, its middle at the origin.
Implant planePlate(const char* article = "M-4322")
{
    const PlannedPlate planned{article, {0, 0, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    return *test::buildAndCheck(plane(), planned).implant;
}

std::string fixed1(float value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", double(value));
    return text;
}

std::string pointText(const glm::vec3& p)
{
    return "(" + fixed1(p.x) + ", " + fixed1(p.y) + ", " + fixed1(p.z) + ")";
}

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

// The break of `implant`, which must be of `expected`.
InvariantBreak requireBreak(const PlateSpec& plate, const Implant& implant, PlateInvariant expected)
{
    const auto found = checkPlateInvariants(plate, implant);
    REQUIRE(found.has_value());
    INFO(found->message);
    REQUIRE(invariantName(found->invariant) == std::string(invariantName(expected)));
    return *found;
}

// The triangle of the shell whose centroid is nearest p.
std::size_t triangleNear(const TriMesh& shell, const glm::vec3& p)
{
    std::size_t best = 0;
    float nearest = 1e30f;
    for (std::size_t t = 0; t < shell.triangles.size(); ++t) {
        const glm::uvec3& tri = shell.triangles[t];
        const glm::vec3 c = (shell.positions[tri.x] + shell.positions[tri.y] + shell.positions[tri.z]) / 3.0f;
        if (glm::distance(c, p) < nearest) {
            nearest = glm::distance(c, p);
            best = t;
        }
    }
    return best;
}

// A point of ring `ring` (0-based) on its annulus, away from its neighbours.
glm::vec3 onRing(const Implant& implant, std::size_t ring)
{
    const ImplantRing& r = implant.rings[ring];
    return r.centre + 2.2f * glm::normalize(glm::cross(r.normal, r.direction)) + 0.5f * r.normal;
}

// Replaces the frames between bar b's ports by points at arc lengths `u` along
// the straight line from port to port, lifted by height(u) along the first
// port's normal.
template <typename Height>
void reshapeBar(Implant& implant, std::size_t b, const std::vector<float>& u, Height height)
{
    std::vector<BarFrame>& frames = implant.bridges[b].frames;
    const BarFrame first = frames.front(), last = frames.back();
    const glm::vec3 along = glm::normalize(last.p - first.p);
    std::vector<BarFrame> reshaped{first};
    for (const float x : u) {
        reshaped.push_back({first.p + x * along + height(x) * first.n, first.n, along, first.sigma + x});
    }
    reshaped.push_back(last);
    frames = reshaped;
}

// A bump of three arcs of radius r (up, down, up) from port to port `length`
// apart: its tangent turns at exactly 1/r over the middle arc, and the bar
// leaves and enters the ports along them.
float threeArcBump(float u, float length, float r)
{
    const float a = 0.25f * length; // r sin(theta): each outer arc's advance
    const float top = 2.0f * (r - std::sqrt(r * r - a * a));
    if (u <= a) {
        return r - std::sqrt(r * r - u * u);
    }
    if (u >= length - a) {
        return r - std::sqrt(r * r - (length - u) * (length - u));
    }
    const float x = u - 2.0f * a;
    return top - r + std::sqrt(r * r - x * x);
}

std::vector<float> evenly(float from, float to, float step)
{
    std::vector<float> u;
    for (float x = from; x < to - 0.5f * step; x += step) {
        u.push_back(x);
    }
    return u;
}

// Every plate of the catalog as the pipeline builds it at `centre` on `surface`, along +X.
void checkBuiltPlates(const Surface& surface, const glm::vec3& centre)
{
    for (const PlateSpec& plate : builtinCatalog().plates()) {
        if (!plate.straight()) {
            continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
        }
        CAPTURE(plate.id);
        const PlannedPlate planned{plate.id, centre, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
        const PlateGeometry geometry = test::buildAndCheck(surface, planned);
        const auto found = checkPlateInvariants(plate, *geometry.implant);
        CHECK_MESSAGE(!found, (found ? found->message : ""));
    }
}

} // namespace

TEST_CASE("every plate built on a plane holds every invariant") { checkBuiltPlates(plane(), {0, 0, 0}); }

// Flat rings on a curved bone: each bar bends from one ring's direction to
// the next's (the builder of 3b65807 did it within 0.5 mm of the ports, at
// radii of 0.9-1.0 mm, a third of the smallest the plate takes).
TEST_CASE("every plate built on a sphere of r = 50 holds every invariant")
{
    const auto sphere = surfaceOf(test::sphereMesh(50.0f, 6));
    checkBuiltPlates(*sphere, {0, 0, 50});
    checkBuiltPlates(*sphere, {30, 20, 36});
}

TEST_CASE("the invariants have names")
{
    CHECK(std::string(invariantName(PlateInvariant::ClosedShell)) == "one closed shell");
    CHECK(std::string(invariantName(PlateInvariant::NoSelfIntersection)) == "no self-intersection");
    CHECK(std::string(invariantName(PlateInvariant::Pitch)) == "pitch");
    CHECK(std::string(invariantName(PlateInvariant::Reach)) == "reach");
    CHECK(std::string(invariantName(PlateInvariant::BarBend)) == "bar bend");
    CHECK(std::string(invariantName(PlateInvariant::BarLength)) == "bar length");
}

TEST_CASE("a shell with a triangle removed or turned over, or turned inside out, is not one closed shell")
{
    const PlateSpec& plate = spec("M-4322");
    const Implant good = planePlate();
    const std::size_t onThird = triangleNear(good.shell, onRing(good, 2));

    Implant removed = good;
    removed.shell.triangles.erase(removed.shell.triangles.begin() + long(onThird));
    // A triangle gone from a closed shell leaves its three edges in one triangle each.
    const InvariantBreak open = requireBreak(plate, removed, PlateInvariant::ClosedShell);
    CHECK(contains(open.message, "3 edges in one triangle only"));
    CHECK(contains(open.message, "near hole 3"));

    Implant flipped = good;
    std::swap(flipped.shell.triangles[onThird].y, flipped.shell.triangles[onThird].z);
    const InvariantBreak turned = requireBreak(plate, flipped, PlateInvariant::ClosedShell);
    CHECK(contains(turned.message, "3 edges walked the same way"));
    CHECK(contains(turned.message, "near hole 3"));

    Implant inside = good;
    for (glm::uvec3& t : inside.shell.triangles) {
        std::swap(t.y, t.z);
    }
    CHECK(contains(requireBreak(plate, inside, PlateInvariant::ClosedShell).message, "inside out"));

    // A second, separate copy of the plate 40 mm along +Y.
    Implant twice = good;
    TriMesh copy = good.shell;
    for (glm::vec3& p : copy.positions) {
        p.y += 40.0f;
    }
    appendMesh(twice.shell, copy);
    CHECK(contains(requireBreak(plate, twice, PlateInvariant::ClosedShell).message, "in 2 pieces"));
}

TEST_CASE("a plate folded so that its end passes through another ring intersects itself")
{
    const PlateSpec& plate = spec("M-4322");
    Implant folded = planePlate();
    // Rolled up over a cylinder of radius r (its axis along Y, above the plate at
    // x = x0), on past the half turn by gamma, and then straight: the end comes
    // down at gamma through the plate. Bending keeps the mesh one closed outward
    // shell; only the end's dive makes it pass through itself.
    const float r = 2.5f, x0 = -1.3f, gamma = 0.61f, turn = 3.14159265f + gamma;
    const auto fold = [&](const glm::vec3& p) {
        const float s = p.x - x0;
        if (s <= 0.0f) {
            return p;
        }
        const float phi = std::min(s / r, turn), rho = r - p.z, straight = std::max(0.0f, s - turn * r);
        return glm::vec3(x0 + rho * std::sin(phi) + straight * std::cos(phi), p.y,
                         r - rho * std::cos(phi) + straight * std::sin(phi));
    };
    for (glm::vec3& p : folded.shell.positions) {
        p = fold(p);
    }
    for (ImplantRing& ring : folded.rings) {
        ring.centre = fold(ring.centre);
    }
    const ShellCheck shell = checkShell(folded.shell);
    REQUIRE(shell.closedOutward());
    REQUIRE(shell.components == 1);

    const InvariantBreak crossing = requireBreak(plate, folded, PlateInvariant::NoSelfIntersection);
    // The end ring (6) comes down through ring 2 (x = -9): the crossing is within
    // both rings' reach, and the message names the ring nearest the point it gives.
    float x = 0, y = 0, z = 0;
    int hole = 0;
    REQUIRE(std::sscanf(crossing.message.c_str(), "triangles near hole %d intersect at (%f, %f, %f)", &hole,
                        &x, &y, &z) == 4);
    const glm::vec3 at(x, y, z);
    CHECK(glm::distance(at, folded.rings[1].centre) < 3.6f);
    CHECK(glm::distance(at, folded.rings[5].centre) < 3.6f);
    int nearest = 0;
    for (std::size_t i = 0; i < folded.rings.size(); ++i) {
        if (glm::distance(at, folded.rings[i].centre) < glm::distance(at, folded.rings[nearest].centre)) {
            nearest = int(i);
        }
    }
    CHECK(hole == nearest + 1);
}

TEST_CASE("with the ring elements, a ring placed rigidly is not tested against itself; a distorted one is")
{
    const PlateSpec& plate = spec("M-4322");
    const RingSet& elements = builtinCatalog().rings();
    const Implant good = planePlate();
    // Six rings: two end rings and four middle ones, each a rigid copy.
    CHECK(findRigidCopies(good.shell, {&elements.end.mesh}, 5e-5f).size() == 2);
    CHECK(findRigidCopies(good.shell, {&elements.middle.mesh}, 5e-5f).size() == 4);
    CHECK_FALSE(checkPlateInvariants(plate, good, &elements));

    // A vertex of ring 3's underside at its rim pulled up 1.5 mm: its triangles
    // now pass through the ring's top face, and the ring is no copy of its element.
    Implant distorted = good;
    const ImplantRing& third = distorted.rings[2];
    const glm::vec3 rim = third.centre + 2.5f * glm::normalize(glm::cross(third.normal, third.direction));
    std::size_t moved = 0;
    for (std::size_t v = 0; v < distorted.shell.positions.size(); ++v) {
        if (glm::distance(distorted.shell.positions[v], rim) <
            glm::distance(distorted.shell.positions[moved], rim)) {
            moved = v;
        }
    }
    REQUIRE(glm::distance(distorted.shell.positions[moved], rim) < 0.01f);
    distorted.shell.positions[moved] += 1.5f * third.normal;
    CHECK(findRigidCopies(distorted.shell, {&elements.middle.mesh}, 5e-5f).size() == 3);
    for (const RingSet* given : {static_cast<const RingSet*>(nullptr), &elements}) {
        const auto found = checkPlateInvariants(plate, distorted, given);
        REQUIRE(found.has_value());
        INFO(found->message);
        CHECK(found->invariant == PlateInvariant::NoSelfIntersection);
        CHECK(contains(found->message, "triangles near hole 3 intersect"));
    }
}

TEST_CASE("a ring moved along the plate breaks the pitch")
{
    const PlateSpec& plate = spec("M-4322");
    Implant moved = planePlate();
    moved.rings[2].centre += 2.0f * moved.rings[2].direction;
    // Rings 2 and 3 were 6 mm apart on the plane; now 8.
    CHECK(requireBreak(plate, moved, PlateInvariant::Pitch).message ==
          "rings 2 and 3 are 8.0 mm apart: the pitch is 6.0 mm (5.25 to 6.35 mm allowed)");

    Implant closer = planePlate();
    closer.rings[4].centre -= 1.0f * closer.rings[4].direction;
    CHECK(contains(requireBreak(plate, closer, PlateInvariant::Pitch).message,
                   "rings 4 and 5 are 5.0 mm apart"));
}

TEST_CASE("a vertex pulled out 30 mm as a spike breaks the reach")
{
    const PlateSpec& plate = spec("M-4322");
    Implant spiked = planePlate();
    // The top of the first ring's outer rim, at the plate's -X tip; pulled up
    // and out, away from the rest of the plate, so the spike crosses nothing.
    std::size_t tip = 0;
    for (std::size_t v = 0; v < spiked.shell.positions.size(); ++v) {
        const glm::vec3& p = spiked.shell.positions[v];
        if (p.z > 0.5f && p.x < spiked.shell.positions[tip].x - 1e-4f) {
            tip = v;
        }
    }
    glm::vec3& p = spiked.shell.positions[tip];
    REQUIRE(p.x == doctest::Approx(-17.5f).epsilon(1e-3));
    p += 30.0f * glm::normalize(glm::vec3(-1, 0, 1));
    const float distance = glm::distance(p, spiked.middle);
    // Half of 35 mm, and 3.5 mm beyond.
    CHECK(requireBreak(plate, spiked, PlateInvariant::Reach).message ==
          "a vertex at " + pointText(p) + " is " + fixed1(distance) +
              " mm from the plate's middle, at most 21.0 mm");
}

TEST_CASE("a bar kinked between its ports breaks the bend")
{
    const PlateSpec& plate = spec("M-4322");
    Implant kinked = planePlate();
    // Bar 2 from ring 2's port (x = -6.5) to ring 3's (x = -5.5): a tent 0.1 mm
    // high whose apex is 0.3 mm from ring 2's port.
    reshapeBar(kinked, 1, evenly(0.05f, 1.0f, 0.05f),
               [](float u) { return u <= 0.3f ? u / 3.0f : 0.1f * (1.0f - u) / 0.7f; });
    const InvariantBreak bend = requireBreak(plate, kinked, PlateInvariant::BarBend);
    float radius = 0, fromRing = 0, x = 0, y = 0, z = 0;
    int bar = 0, ring = 0;
    REQUIRE(
        std::sscanf(bend.message.c_str(),
                    "bar %d bends to a %f mm radius %f mm from ring %d (at least 3.0 mm), at (%f, %f, %f)",
                    &bar, &radius, &fromRing, &ring, &x, &y, &z) == 7);
    CHECK(bar == 2);
    CHECK(ring == 2);
    CHECK(radius < 3.0f);
    // The apex: 0.32 mm along the tent from the port, at x = -6.2, 0.1 mm up.
    CHECK(fromRing == doctest::Approx(std::hypot(0.3f, 0.1f)).epsilon(0.2));
    CHECK(glm::distance(glm::vec3(x, y, z), glm::vec3(-6.2f, 0.0f, 0.1f)) < 0.11f);
}

TEST_CASE("a bar bent exactly at the smallest radius holds; a tighter one does not")
{
    const PlateSpec& plate = spec("M-4322");
    REQUIRE(plate.system.minBendRadius == 3.0f);
    const Implant good = planePlate();
    const float length = glm::distance(good.bridges[1].frames.front().p, good.bridges[1].frames.back().p);
    REQUIRE(length == doctest::Approx(1.0f).epsilon(1e-4));
    // Frames evenly spaced, and unevenly: 0.05 mm from each port and 0.25 mm apart between.
    for (const std::vector<float>& u : {evenly(0.05f, length, 0.05f), evenly(0.02f, length, 0.02f),
                                        std::vector<float>{0.05f, 0.3f, 0.55f, 0.8f, 0.95f}}) {
        Implant atRadius = good;
        reshapeBar(atRadius, 1, u, [&](float x) { return threeArcBump(x, length, 3.0f); });
        const auto found = checkPlateInvariants(plate, atRadius);
        CHECK_MESSAGE(!found, (found ? found->message : ""));

        // A third tighter, at the frames' any spacing.
        Implant tighter = good;
        reshapeBar(tighter, 1, u, [&](float x) { return threeArcBump(x, length, 2.0f); });
        const InvariantBreak bend = requireBreak(plate, tighter, PlateInvariant::BarBend);
        CHECK(contains(bend.message, "bar 2 bends to a "));
    }
    // A sixth tighter where the frames are close enough to tell.
    Implant tighter = good;
    reshapeBar(tighter, 1, evenly(0.05f, length, 0.05f),
               [&](float x) { return threeArcBump(x, length, 2.5f); });
    requireBreak(plate, tighter, PlateInvariant::BarBend);
}

TEST_CASE("a bar's frames stretched break its length")
{
    const PlateSpec& plate = spec("M-4322");
    Implant stretched = planePlate();
    std::vector<BarFrame>& frames = stretched.bridges[3].frames;
    const glm::vec3 from = frames.front().p;
    for (BarFrame& frame : frames) {
        frame.p = from + 2.0f * (frame.p - from);
    }
    // Bar 4 runs straight from port to port, 6 - 5 = 1 mm; stretched twice as long.
    CHECK(requireBreak(plate, stretched, PlateInvariant::BarLength).message ==
          "bar 4 is 2.0 mm long from port to port: it should be 1.0 mm (0.25 to 1.35 mm allowed)");
}

TEST_CASE("the first invariant broken is the one reported")
{
    const PlateSpec& plate = spec("M-4138");
    Implant both = planePlate("M-4138");
    both.rings[3].centre += 3.0f * both.rings[3].direction; // pitch
    both.shell.triangles.pop_back();                        // and the shell
    CHECK(checkPlateInvariants(plate, both)->invariant == PlateInvariant::ClosedShell);
}
