// The ring elements: the committed rings/*.obj are the generator's output, each
// ring is a shell open exactly at its four-vertex port loops, and no ring
// crosses itself (the plate check relies on it for rings placed rigidly).
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <utility>

#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/catalog/catalog.h"
#include "planning/catalog/catalog_rings.h"

using namespace platefit;

namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

Edge undirected(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

// Edges used by exactly one triangle, counted independently of checkShell.
std::set<Edge> boundaryEdges(const TriMesh& mesh)
{
    std::map<Edge, int> uses;
    for (const glm::uvec3& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            ++uses[undirected(t[k], t[(k + 1) % 3])];
        }
    }
    std::set<Edge> boundary;
    for (const auto& [edge, count] : uses) {
        if (count == 1) {
            boundary.insert(edge);
        }
    }
    return boundary;
}

float radial(const glm::vec3& p) { return std::hypot(p.x, p.z); }

const PlateSpec& anyPlate(const Catalog& catalog) { return catalog.plates().front(); }

} // namespace

TEST_CASE("the committed ring OBJs are exactly what the generator writes")
{
    Expected<std::vector<RingFile>> files = generateBuiltinRingFiles();
    REQUIRE_MESSAGE(files.ok(), files.error());
    REQUIRE(files->size() == 3);
    for (const RingFile& file : *files) {
        std::ifstream in(std::string(PLATEFIT_SOURCE_DIR) + "/rings/" + file.name, std::ios::binary);
        REQUIRE_MESSAGE(in.good(), "rings/" << file.name << " is missing");
        const std::string committed{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        CHECK_MESSAGE(committed == file.text,
                      "rings/" << file.name
                               << " differs from the generator: run platefit_ring_generator rings");
    }
}

TEST_CASE("each ring is a shell open exactly at its port loops")
{
    Expected<Catalog> catalog = Catalog::builtin();
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    const PlateSpec& plate = anyPlate(*catalog);
    const float radius = 0.5f * plate.ringOuterDiameter;
    const RingSet& rings = catalog->rings();
    const struct {
        const char* name;
        const RingElement* ring;
        std::vector<std::string> ports;
    } cases[] = {{"end", &rings.end, {"port_-z"}},
                 {"middle", &rings.middle, {"port_-z", "port_+z"}},
                 {"angle", &rings.angle, {"port_-z", "port_+x"}}};
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const RingElement& ring = *c.ring;
        REQUIRE(ring.ports.size() == c.ports.size());

        std::set<Edge> loopEdges;
        TriMesh capped = ring.mesh;
        for (std::size_t k = 0; k < ring.ports.size(); ++k) {
            const RingPort& port = ring.ports[k];
            CHECK(port.name == c.ports[k]);
            const std::set<std::uint32_t> distinct(port.loop.begin(), port.loop.end());
            CHECK(distinct.size() == 4);
            int bottom = 0;
            for (std::size_t v = 0; v < 4; ++v) {
                loopEdges.insert(undirected(port.loop[v], port.loop[(v + 1) % 4]));
                const glm::vec3& p = ring.mesh.positions[port.loop[v]];
                bottom += p.y == doctest::Approx(0.0f) ? 1 : 0;
                CHECK((p.y == doctest::Approx(0.0f) || p.y == doctest::Approx(plate.thickness)));
                // The loop's plane sits at the rim's reach along the port direction.
                CHECK(glm::dot(p, port.direction) == doctest::Approx(radius).epsilon(1e-5));
                const float lateral = glm::length(p - glm::dot(p, port.direction) * port.direction -
                                                  glm::vec3(0.0f, p.y, 0.0f));
                CHECK(lateral == doctest::Approx(0.5f * plate.barWidth).epsilon(1e-5));
            }
            CHECK(bottom == 2);
            // The loop is the missing end face, so adding it closes the shell.
            capped.triangles.push_back({port.loop[0], port.loop[1], port.loop[2]});
            capped.triangles.push_back({port.loop[0], port.loop[2], port.loop[3]});
        }
        CHECK(boundaryEdges(ring.mesh) == loopEdges);
        const ShellCheck open = checkShell(ring.mesh);
        CHECK(open.nonManifoldEdges == 0);
        CHECK(open.misorientedEdges == 0);
        CHECK(open.boundaryEdges == 4 * ring.ports.size());

        const ShellCheck closed = checkShell(capped);
        CHECK(closed.closedOutward());
        CHECK(closed.components == 1);
        CHECK(closed.eulerCharacteristic == 0); // a solid with one through hole: a torus

        // Volume: disk minus the cylindrical hole and the 90 degree countersink
        // cone, plus the tabs between the rim and the port planes (polygons
        // inscribed in the circles make it a little smaller).
        const double rh = 0.5 * plate.holeDiameter, rc = 0.5 * plate.countersinkDiameter;
        const double depth = rc - rh, t = plate.thickness, hw = 0.5 * plate.barWidth, r = radius;
        const double cone = M_PI * depth / 3.0 * (rh * rh + rh * rc + rc * rc);
        // A tab: the strip |lateral| <= hw from the centre out to r, minus its part inside the disk.
        const double tab = 2.0 * hw * r - (hw * std::sqrt(r * r - hw * hw) + r * r * std::asin(hw / r));
        const double expected = M_PI * r * r * t - M_PI * rh * rh * (t - depth) - cone +
                                static_cast<double>(ring.ports.size()) * tab * t;
        CHECK(closed.volume == doctest::Approx(expected).epsilon(0.01));

        // The screw hole: the vertices nearest the axis lie on the hole's circle,
        // the top face opens to the countersink's.
        float nearest = 1e9f, nearestTop = 1e9f;
        int onHole = 0;
        for (const glm::vec3& p : ring.mesh.positions) {
            CHECK(p.y >= -1e-6f);
            CHECK(p.y <= plate.thickness + 1e-6f);
            CHECK(radial(p) <= std::hypot(radius, 0.5f * plate.barWidth) + 1e-5f);
            nearest = std::min(nearest, radial(p));
            if (p.y == doctest::Approx(plate.thickness)) {
                nearestTop = std::min(nearestTop, radial(p));
            }
            onHole += p.y == doctest::Approx(0.0f) && radial(p) == doctest::Approx(rh).epsilon(1e-5) ? 1 : 0;
        }
        CHECK(nearest == doctest::Approx(rh).epsilon(1e-5));
        CHECK(nearestTop == doctest::Approx(rc).epsilon(1e-5));
        CHECK(onHole >= 24);

        // Flat faces point the right way geometrically, not only consistently.
        for (std::size_t i = 0; i < ring.mesh.triangles.size(); ++i) {
            const glm::uvec3 tri = ring.mesh.triangles[i];
            const float y0 = ring.mesh.positions[tri.x].y;
            const bool flat = y0 == ring.mesh.positions[tri.y].y && y0 == ring.mesh.positions[tri.z].y;
            if (flat) {
                const float ny = triangleAreaNormal(ring.mesh, i).y;
                CHECK((y0 == 0.0f ? ny < 0.0f : ny > 0.0f));
            }
        }
    }
}

TEST_CASE("rings follow the catalog's dimensions, not constants")
{
    RingDimensions wide{1.5f, 7.0f, 3.0f, 5.0f, 3.0f};
    Expected<RingElement> ring = generateRing(wide, {{0, 0, -1}, {0, 0, 1}});
    REQUIRE_MESSAGE(ring.ok(), ring.error());
    float top = 0.0f, nearest = 1e9f;
    for (const glm::vec3& p : ring->mesh.positions) {
        top = std::max(top, p.y);
        nearest = std::min(nearest, radial(p));
    }
    CHECK(top == doctest::Approx(1.5f));
    CHECK(nearest == doctest::Approx(1.5f));
    const glm::vec3& corner = ring->mesh.positions[ring->ports[0].loop[0]];
    CHECK(-corner.z == doctest::Approx(3.5f));
    CHECK(std::abs(corner.x) == doctest::Approx(1.5f));

    CHECK_FALSE(generateRing({1.0f, 5.0f, 2.1f, 6.0f, 2.0f}, {{0, 0, -1}}).ok()); // countersink past the rim
    CHECK_FALSE(
        generateRing({0.5f, 5.0f, 2.1f, 3.6f, 2.0f}, {{0, 0, -1}}).ok()); // countersink deeper than plate
    CHECK_FALSE(generateRing(wide, {{0, 1, 0}}).ok());                    // a port out of the plane
}

TEST_CASE("no ring element crosses itself")
{
    const Catalog catalog = Catalog::builtin().value();
    for (const RingElement* ring : {&catalog.rings().end, &catalog.rings().middle, &catalog.rings().angle}) {
        const auto crossing = findSelfCrossing(ring->mesh, 1e-4f);
        CHECK_MESSAGE(!crossing, (crossing ? crossing->first : 0));
    }
}
