// Shaped plates in the catalog: the built-in layouts as the design lists them,
// plates found by id or article, mirror images, and the elements each layout
// is made of (bad layouts: catalog_layout_errors_test).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "planning/catalog/catalog.h"
#include "planning/catalog/catalog_rings.h"
#include "planning/catalog/detail/catalog_io.h"
#include "planning/catalog_files.h"

using namespace platefit;

namespace {

using Points = std::vector<glm::vec2>;
using Bars = std::vector<std::array<int, 2>>;

void checkPoints(const Points& actual, const Points& expected)
{
    REQUIRE(actual.size() == expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
        CAPTURE(i);
        CHECK(actual[i].x == doctest::Approx(expected[i].x).epsilon(1e-6));
        CHECK(actual[i].y == doctest::Approx(expected[i].y).epsilon(1e-6));
    }
}

} // namespace

TEST_CASE("the built-in catalog holds the three straight plates and seven shaped ones")
{
    const Catalog catalog = Catalog::builtin().value();
    REQUIRE(catalog.plates().size() == 10);
    const struct {
        const char* id;
        const char* group;
    } expected[] = {{"M-4138", "straight"}, {"M-4320", "straight"}, {"M-4322", "straight"}, {"L4-left", "L"},
                    {"L4-right", "L"},      {"T5", "T/Y/X"},        {"Y5", "T/Y/X"},        {"X4", "T/Y/X"},
                    {"DY6", "T/Y/X"},       {"orbit8", "curved"}};
    for (std::size_t i = 0; i < catalog.plates().size(); ++i) {
        const PlateSpec& plate = catalog.plates()[i];
        CAPTURE(plate.id);
        CHECK(plate.id == expected[i].id);
        CHECK(plate.group == expected[i].group);
        CHECK_FALSE(plate.description.empty());
        CHECK(plate.straight() == (i < 3));
        if (plate.straight()) {
            // Straight plates keep their vendor's number as their id, and a layout derived from pitches.
            CHECK(plate.article == std::optional<std::string>(plate.id));
            CHECK(plate.layout == straightLayout(plate.pitches));
            CHECK(catalog.layoutElements(plate) == nullptr);
        } else {
            CHECK_FALSE(plate.article.has_value());
            CHECK(plate.pitches.empty());
            CHECK(plate.thickness == 1.0f);
            CHECK(plate.ringOuterDiameter == 5.0f);
            CHECK(plate.holeDiameter == doctest::Approx(2.1f));
            CHECK(plate.countersinkDiameter == doctest::Approx(3.6f));
            CHECK(plate.barWidth == 2.0f);
            CHECK(plate.system.name == "Modus 2.0");
        }
    }
    const PlateLayout& straight = catalog.find("M-4322")->layout;
    checkPoints(straight.holes, {{-15, 0}, {-9, 0}, {-3, 0}, {3, 0}, {9, 0}, {15, 0}});
    CHECK(straight.bars == Bars{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
}

TEST_CASE("each shaped plate's layout is the one the design lists")
{
    const Catalog catalog = Catalog::builtin().value();
    const float d = 4.2426f;
    const struct {
        const char* id;
        Points holes;
        Points nodes;
        Bars bars;
    } expected[] = {
        {"L4-left", {{0, 0}, {6, 0}, {12, 0}, {0, 6}}, {}, {{0, 1}, {1, 2}, {0, 3}}},
        {"L4-right", {{0, 0}, {6, 0}, {12, 0}, {0, -6}}, {}, {{0, 1}, {1, 2}, {0, 3}}},
        {"T5", {{-6, 0}, {0, 0}, {6, 0}, {0, -6}, {0, -12}}, {}, {{0, 1}, {1, 2}, {1, 3}, {3, 4}}},
        {"Y5", {{-12, 0}, {-6, 0}, {0, 0}, {d, d}, {d, -d}}, {}, {{0, 1}, {1, 2}, {2, 3}, {2, 4}}},
        {"X4", {{5, 3}, {-5, 3}, {-5, -3}, {5, -3}}, {{0, 0}}, {{4, 0}, {4, 1}, {4, 2}, {4, 3}}},
        {"DY6",
         {{-3, 0}, {3, 0}, {7.2426f, d}, {7.2426f, -d}, {-7.2426f, d}, {-7.2426f, -d}},
         {},
         {{0, 1}, {1, 2}, {1, 3}, {0, 4}, {0, 5}}},
    };
    for (const auto& e : expected) {
        CAPTURE(e.id);
        const PlateSpec* plate = catalog.find(e.id);
        REQUIRE(plate != nullptr);
        checkPoints(plate->layout.holes, e.holes);
        checkPoints(plate->layout.nodes, e.nodes);
        CHECK(plate->layout.bars == e.bars);
        CHECK(plate->holes() == int(e.holes.size()));
    }
    // X4: four holes at (+-5, +-3) around one node at the centre, a bar to each.
    const PlateSpec& x4 = *catalog.find("X4");
    CHECK(x4.layout.vertices() == 5);
    CHECK(x4.layout.isNode(4));
    CHECK_FALSE(x4.layout.isNode(3));
    for (const glm::vec2& hole : x4.layout.holes) {
        CHECK(std::abs(hole.x) == 5.0f);
        CHECK(std::abs(hole.y) == 3.0f);
    }

    // orbit8: eight holes on the circle of radius 25 about (0, 25), 6 mm chords apart, symmetric.
    const PlateSpec& orbit = *catalog.find("orbit8");
    CHECK(orbit.group == "curved");
    REQUIRE(orbit.holes() == 8);
    CHECK(orbit.layout.nodes.empty());
    for (std::size_t k = 0; k < 8; ++k) {
        CAPTURE(k);
        const glm::vec2 hole = orbit.layout.holes[k];
        CHECK(glm::distance(hole, glm::vec2(0.0f, 25.0f)) == doctest::Approx(25.0f).epsilon(1e-5));
        CHECK(hole.x == doctest::Approx(-orbit.layout.holes[7 - k].x));
        CHECK(hole.y == doctest::Approx(orbit.layout.holes[7 - k].y));
        if (k < 7) {
            CHECK(glm::distance(hole, orbit.layout.holes[k + 1]) == doctest::Approx(6.0f).epsilon(2e-5));
            CHECK(orbit.layout.bars[k] == std::array<int, 2>{int(k), int(k) + 1});
        }
    }
    CHECK(orbit.layout.bars.size() == 7);
    // Its widest span, end hole to end hole, plus a ring.
    CHECK(orbit.overallLength() == doctest::Approx(2.0f * 18.6499f + 5.0f));
}

TEST_CASE("plates are found by id or article, and L plates are each other's mirror image")
{
    const Catalog catalog = Catalog::builtin().value();
    REQUIRE(catalog.find("T5") != nullptr);
    CHECK(catalog.find("T5")->id == "T5");
    CHECK(catalog.find("M-4322") == &catalog.plates()[2]); // by article (which is also its id)
    CHECK(catalog.find("t5") == nullptr);
    CHECK(catalog.find("") == nullptr);

    const PlateSpec& left = *catalog.find("L4-left");
    const PlateSpec& right = *catalog.find("L4-right");
    CHECK(catalog.mirrorOf(left) == &right);
    CHECK(catalog.mirrorOf(right) == &left);
    CHECK(mirroredLayout(left.layout) == right.layout);
    CHECK(catalog.mirrorOf(*catalog.find("T5")) == nullptr);
    CHECK(catalog.mirrorOf(*catalog.find("M-4322")) == nullptr); // its own mirror image
    CHECK(catalog.mirrorOf(*catalog.find("X4")) == nullptr);
}

TEST_CASE("a user's catalog names a plate by an id of its own, its article beside it")
{
    const std::string text = R"({"format_version": 2, "plates": [
        {"id": "long-4", "article": "A-100", "description": "a", "pitches": [6, 6, 6], )" +
                             std::string(test::kRingDimensions) + R"(},
        {"id": "Y-3", "article": null, "group": "T/Y/X", "description": "b",
         "holes": [[-6, 0], [4, 4], [4, -4]], "nodes": [[0, 0]], "bars": [[3, 0], [3, 1], [3, 2]], )" +
                             std::string(test::kRingDimensions) + "}]}";
    const Catalog catalog = Catalog::fromFile(test::writeCatalogFile("ids.json", text)).value();
    REQUIRE(catalog.plates().size() == 2);
    CHECK(catalog.find("long-4") == catalog.find("A-100"));
    CHECK(catalog.find("long-4")->group == "straight"); // the default for a plate with pitches
    CHECK(catalog.find("long-4")->holes() == 4);
    const PlateSpec& y = *catalog.find("Y-3");
    CHECK(y.holes() == 3);
    const std::vector<RingElement>* elements = catalog.layoutElements(y);
    REQUIRE(elements != nullptr);
    REQUIRE(elements->size() == 4);
    CHECK((*elements)[3].ports.size() == 3); // the node
    CHECK((*elements)[0].ports.size() == 1);
    // Another catalog's plate of the same id is not this one's.
    PlateSpec other = y;
    other.layout.holes[0].x = -7.0f;
    CHECK(catalog.layoutElements(other) == nullptr);
}

TEST_CASE("each vertex's element has a port along each of its bars, in the order of the bars")
{
    const Catalog catalog = Catalog::builtin().value();
    for (const PlateSpec& plate : catalog.plates()) {
        if (plate.straight()) {
            continue;
        }
        CAPTURE(plate.id);
        const std::vector<RingElement>* elements = catalog.layoutElements(plate);
        REQUIRE(elements != nullptr);
        REQUIRE(int(elements->size()) == plate.layout.vertices());
        for (int v = 0; v < plate.layout.vertices(); ++v) {
            CAPTURE(v);
            std::vector<glm::vec2> toward;
            for (const std::array<int, 2>& bar : plate.layout.bars) {
                if (bar[0] == v || bar[1] == v) {
                    const int other = bar[0] == v ? bar[1] : bar[0];
                    toward.push_back(glm::normalize(plate.layout.vertex(other) - plate.layout.vertex(v)));
                }
            }
            const RingElement& element = (*elements)[std::size_t(v)];
            REQUIRE(element.ports.size() == toward.size());
            for (std::size_t k = 0; k < toward.size(); ++k) {
                // Layout +x is the element's +Z, layout +y its +X.
                const glm::vec3 axis(toward[k].y, 0.0f, toward[k].x);
                CHECK(glm::length(element.ports[k].direction - axis) < 1e-6f);
                CHECK(portDirection(element.ports[k].name).has_value());
                CHECK(glm::length(*portDirection(element.ports[k].name) - axis) < 1e-5f);
            }
            // A node has no screw hole: nothing of it lies near the axis but its centre.
            bool nearAxis = false;
            for (const glm::vec3& p : element.mesh.positions) {
                nearAxis = nearAxis || (std::hypot(p.x, p.z) > 1e-6f && std::hypot(p.x, p.z) < 1.5f);
            }
            CHECK(nearAxis == !plate.layout.isNode(v));
        }
    }
    CHECK(layoutPortAxis({1.0f, 0.0f}) == glm::vec3(0, 0, 1));
    CHECK(layoutPortAxis({0.0f, 1.0f}) == glm::vec3(1, 0, 0));
}
