// The ring elements: the committed rings/*.obj are the generator's output, each
// ring (and each ring and node of a shaped plate's layout) is a shell open
// exactly at its four-vertex port loops, and no ring crosses itself (the plate
// check relies on it for rings placed rigidly).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <utility>

#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/catalog/catalog.h"
#include "planning/catalog/catalog_rings.h"
#include "planning/catalog/detail/catalog_io.h"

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

// The checks every element passes: a shell open exactly at its four-vertex port
// loops (each the missing end face of a bar-width x thickness tab, at the rim's
// reach along its port), closed and outward when they are capped, with the
// volume of a disk with tabs (less the screw hole and countersink of a ring),
// and flat faces that point up on top and down at the bottom.
void checkElement(const RingElement& element, const PlateSpec& plate, bool hole)
{
    const float radius = 0.5f * plate.ringOuterDiameter;
    std::set<Edge> loopEdges;
    TriMesh capped = element.mesh;
    for (std::size_t k = 0; k < element.ports.size(); ++k) {
        const RingPort& port = element.ports[k];
        CAPTURE(port.name);
        CHECK(glm::length(port.direction) == doctest::Approx(1.0f));
        CHECK(port.direction.y == 0.0f);
        const std::set<std::uint32_t> distinct(port.loop.begin(), port.loop.end());
        CHECK(distinct.size() == 4);
        int bottom = 0;
        for (std::size_t v = 0; v < 4; ++v) {
            loopEdges.insert(undirected(port.loop[v], port.loop[(v + 1) % 4]));
            const glm::vec3& p = element.mesh.positions[port.loop[v]];
            bottom += p.y == doctest::Approx(0.0f) ? 1 : 0;
            CHECK((p.y == doctest::Approx(0.0f) || p.y == doctest::Approx(plate.thickness)));
            // The loop's plane sits at the rim's reach along the port direction.
            CHECK(glm::dot(p, port.direction) == doctest::Approx(radius).epsilon(1e-5));
            const float lateral =
                glm::length(p - glm::dot(p, port.direction) * port.direction - glm::vec3(0.0f, p.y, 0.0f));
            CHECK(lateral == doctest::Approx(0.5f * plate.barWidth).epsilon(1e-5));
        }
        CHECK(bottom == 2);
        // The loop is the missing end face, so adding it closes the shell.
        capped.triangles.push_back({port.loop[0], port.loop[1], port.loop[2]});
        capped.triangles.push_back({port.loop[0], port.loop[2], port.loop[3]});
    }
    CHECK(boundaryEdges(element.mesh) == loopEdges);
    const ShellCheck open = checkShell(element.mesh);
    CHECK(open.nonManifoldEdges == 0);
    CHECK(open.misorientedEdges == 0);
    CHECK(open.boundaryEdges == 4 * element.ports.size());

    const ShellCheck closed = checkShell(capped);
    CHECK(closed.closedOutward());
    CHECK(closed.components == 1);
    // A ring is a solid with one through hole (a torus); a node a solid ball.
    CHECK(closed.eulerCharacteristic == (hole ? 0 : 2));

    // Volume: disk minus the cylindrical hole and the 90 degree countersink
    // cone, plus the tabs between the rim and the port planes (polygons
    // inscribed in the circles make it a little smaller).
    const double rh = 0.5 * plate.holeDiameter, rc = 0.5 * plate.countersinkDiameter;
    const double depth = rc - rh, t = plate.thickness, hw = 0.5 * plate.barWidth, r = radius;
    const double cone = M_PI * depth / 3.0 * (rh * rh + rh * rc + rc * rc);
    // A tab: the strip |lateral| <= hw from the centre out to r, minus its part inside the disk.
    const double tab = 2.0 * hw * r - (hw * std::sqrt(r * r - hw * hw) + r * r * std::asin(hw / r));
    const double screw = hole ? M_PI * rh * rh * (t - depth) + cone : 0.0;
    const double expected = M_PI * r * r * t - screw + static_cast<double>(element.ports.size()) * tab * t;
    CHECK(closed.volume == doctest::Approx(expected).epsilon(0.01));

    // The screw hole: the vertices nearest the axis lie on the hole's circle,
    // the top face opens to the countersink's. A node's nearest are its centres.
    float nearest = 1e9f, nearestTop = 1e9f;
    int onHole = 0;
    for (const glm::vec3& p : element.mesh.positions) {
        CHECK(p.y >= -1e-6f);
        CHECK(p.y <= plate.thickness + 1e-6f);
        CHECK(radial(p) <= std::hypot(radius, 0.5f * plate.barWidth) + 1e-5f);
        nearest = std::min(nearest, radial(p));
        if (p.y == doctest::Approx(plate.thickness)) {
            nearestTop = std::min(nearestTop, radial(p));
        }
        onHole += p.y == doctest::Approx(0.0f) && radial(p) == doctest::Approx(rh).epsilon(1e-5) ? 1 : 0;
    }
    CHECK(nearest == doctest::Approx(hole ? rh : 0.0).epsilon(1e-5));
    CHECK(nearestTop == doctest::Approx(hole ? rc : 0.0).epsilon(1e-5));
    CHECK(onHole >= (hole ? 24 : 0));

    // Flat faces point the right way geometrically, not only consistently.
    for (std::size_t i = 0; i < element.mesh.triangles.size(); ++i) {
        const glm::uvec3 tri = element.mesh.triangles[i];
        const float y0 = element.mesh.positions[tri.x].y;
        const bool flat = y0 == element.mesh.positions[tri.y].y && y0 == element.mesh.positions[tri.z].y;
        if (flat) {
            const float ny = triangleAreaNormal(element.mesh, i).y;
            CHECK((y0 == 0.0f ? ny < 0.0f : ny > 0.0f));
        }
    }
}

} // namespace

TEST_CASE("the committed ring OBJs are exactly what the generator writes")
{
    Expected<std::vector<RingFile>> files = generateBuiltinRingFiles();
    REQUIRE_MESSAGE(files.ok(), files.error());
    // The three rings of straight plates, and the junctions of T5, Y5 (also DY6's hole 1), X4 and DY6.
    std::set<std::string> names;
    for (const RingFile& file : *files) {
        names.insert(file.name);
    }
    CHECK(names == std::set<std::string>{"ring_end.obj", "ring_middle.obj", "ring_angle.obj", "ring_T5_1.obj",
                                         "ring_Y5_2.obj", "node_X4_0.obj", "ring_DY6_0.obj"});
    for (const RingFile& file : *files) {
        std::ifstream in(std::string(PLATEFIT_SOURCE_DIR) + "/rings/" + file.name, std::ios::binary);
        REQUIRE_MESSAGE(in.good(), "rings/" << file.name << " is missing");
        const std::string committed{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        CHECK_MESSAGE(committed == file.text,
                      "rings/" << file.name
                               << " differs from the generator: run platefit_ring_generator rings");
        // Each reads back as an element with the ports it was written with.
        Expected<RingElement> read = parseRingObj(file.text, file.name);
        REQUIRE_MESSAGE(read.ok(), read.error());
        CHECK(read->ports.size() >= 1);
    }
    // Nothing stale: every OBJ in rings/ is one the generator writes.
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(PLATEFIT_SOURCE_DIR) + "/rings")) {
        if (entry.path().extension() == ".obj") {
            CHECK_MESSAGE(names.count(entry.path().filename().string()) == 1,
                          "rings/" << entry.path().filename().string() << " is not written by the generator");
        }
    }
}

TEST_CASE("a junction file holds the element of every vertex it names")
{
    const Catalog catalog = Catalog::builtin().value();
    Expected<std::vector<RingFile>> files = generateJunctionFiles(catalog.plates());
    REQUIRE_MESSAGE(files.ok(), files.error());
    const struct {
        const char* file;
        const char* plate;
        int vertex;
        std::vector<std::string> ports;
    } uses[] = {{"ring_T5_1.obj", "T5", 1, {"port_-z", "port_+z", "port_-x"}},
                {"ring_Y5_2.obj", "Y5", 2, {"port_-z", "port_45deg", "port_135deg"}},
                {"ring_Y5_2.obj", "DY6", 1, {"port_-z", "port_45deg", "port_135deg"}},
                {"ring_DY6_0.obj", "DY6", 0, {"port_+z", "port_-45deg", "port_-135deg"}},
                {"node_X4_0.obj",
                 "X4",
                 4,
                 {"port_59.0362deg", "port_-59.0362deg", "port_-120.9638deg", "port_120.9638deg"}}};
    for (const auto& use : uses) {
        CAPTURE(use.file);
        CAPTURE(use.plate);
        const auto file =
            std::find_if(files->begin(), files->end(), [&](const RingFile& f) { return f.name == use.file; });
        REQUIRE(file != files->end());
        const PlateSpec& plate = *catalog.find(use.plate);
        const RingElement& element = catalog.layoutElements(plate)->at(std::size_t(use.vertex));
        const Expected<RingElement> read = parseRingObj(file->text, use.file);
        REQUIRE_MESSAGE(read.ok(), read.error());
        CHECK(read->mesh.triangles == element.mesh.triangles);
        REQUIRE(read->mesh.positions.size() == element.mesh.positions.size());
        for (std::size_t i = 0; i < element.mesh.positions.size(); ++i) {
            CHECK(glm::length(read->mesh.positions[i] - element.mesh.positions[i]) < 2e-6f);
        }
        REQUIRE(read->ports.size() == use.ports.size());
        for (std::size_t k = 0; k < use.ports.size(); ++k) {
            CHECK(read->ports[k].name == use.ports[k]);
            CHECK(element.ports[k].name == use.ports[k]);
            CHECK(glm::length(read->ports[k].direction - element.ports[k].direction) < 1e-5f);
            CHECK(read->ports[k].loop == element.ports[k].loop);
        }
    }
}

TEST_CASE("each ring is a shell open exactly at its port loops")
{
    Expected<Catalog> catalog = Catalog::builtin();
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    const PlateSpec& plate = anyPlate(*catalog);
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
        REQUIRE(c.ring->ports.size() == c.ports.size());
        for (std::size_t k = 0; k < c.ports.size(); ++k) {
            CHECK(c.ring->ports[k].name == c.ports[k]);
        }
        checkElement(*c.ring, plate, true);
    }
}

TEST_CASE("each shaped plate's rings and nodes are shells open exactly at their port loops")
{
    const Catalog catalog = Catalog::builtin().value();
    int nodes = 0;
    for (const PlateSpec& plate : catalog.plates()) {
        const std::vector<RingElement>* elements = catalog.layoutElements(plate);
        if (plate.straight()) {
            CHECK(elements == nullptr);
            continue;
        }
        CAPTURE(plate.id);
        REQUIRE(elements != nullptr);
        for (int v = 0; v < plate.layout.vertices(); ++v) {
            CAPTURE(v);
            checkElement((*elements)[std::size_t(v)], plate, !plate.layout.isNode(v));
            nodes += plate.layout.isNode(v) ? 1 : 0;
        }
    }
    CHECK(nodes == 1); // X4's
}

TEST_CASE("a node has the ring's rim and tabs, closed over where a ring has its hole")
{
    const RingDimensions dims{1.0f, 5.0f, 2.1f, 3.6f, 2.0f};
    const std::vector<glm::vec3> axes{glm::normalize(glm::vec3(1, 0, 1)), {0, 0, -1}, {-1, 0, 0}};
    Expected<RingElement> node = generateNode(dims, axes);
    Expected<RingElement> ring = generateRing(dims, axes);
    REQUIRE_MESSAGE(node.ok(), node.error());
    REQUIRE(ring.ok());
    REQUIRE(node->ports.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(node->ports[k].name == ring->ports[k].name);
        CHECK(node->ports[k].direction == axes[k]);
        for (std::size_t v = 0; v < 4; ++v) {
            CHECK(node->mesh.positions[node->ports[k].loop[v]] ==
                  ring->mesh.positions[ring->ports[k].loop[v]]);
        }
    }
    // Ports closer than their tabs allow are refused, by the same angle the catalog checks.
    const float least = minPortAngle(dims);
    CHECK(glm::degrees(least) == doctest::Approx(2.0 * glm::degrees(std::asin(0.4)) + 3.75).epsilon(1e-4));
    const float inside = 0.98f * least, outside = 1.02f * least;
    CHECK_FALSE(generateNode(dims, {{0, 0, 1}, {std::sin(inside), 0, std::cos(inside)}}).ok());
    CHECK(generateNode(dims, {{0, 0, 1}, {std::sin(outside), 0, std::cos(outside)}}).ok());
    CHECK_FALSE(generateNode({1.0f, 5.0f, 2.1f, 3.6f, 5.0f}, {{0, 0, 1}}).ok()); // a bar as wide as the rim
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

TEST_CASE("no element of a shaped plate crosses itself")
{
    const Catalog catalog = Catalog::builtin().value();
    for (const PlateSpec& plate : catalog.plates()) {
        const std::vector<RingElement>* elements = catalog.layoutElements(plate);
        for (std::size_t v = 0; elements && v < elements->size(); ++v) {
            CAPTURE(plate.id);
            CAPTURE(v);
            const auto crossing = findSelfCrossing((*elements)[v].mesh, 1e-4f);
            CHECK_MESSAGE(!crossing, (crossing ? crossing->first : 0));
        }
    }
}
