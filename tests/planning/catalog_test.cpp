// The plate catalog: the built-in plates, a user's plates.json and its errors,
// and the ring OBJ text format.
#include <doctest/doctest.h>

#include <filesystem>

#include "planning/catalog/catalog.h"
#include "planning/catalog/detail/catalog_io.h"
#include "planning/catalog_files.h"

using namespace platefit;

namespace {

// A one-plate catalog (format 1 unless told) with the built-in ring dimensions;
// `dimensions` replaces the dimension fields.
std::string userCatalog(const std::string& dimensions = R"("thickness": 1.0, "ring_outer_diameter": 5.0,
      "hole_diameter": 2.1, "countersink_diameter": 3.6, "bar_width": 2.0)",
                        const std::string& version = "1")
{
    return R"({"format_version": )" + version +
           R"(, "plates": [{"article": "X-3", "description": "test plate",
      "pitches": [7.0, 8.0], )" +
           dimensions + "}]}";
}

} // namespace

TEST_CASE("the built-in catalog holds the three straight plates of the design")
{
    Expected<Catalog> catalog = Catalog::builtin();
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    REQUIRE(catalog->plates().size() == 10); // and seven shaped ones (catalog_layout_test)
    const struct {
        const char* article;
        int holes;
        float length;
        std::vector<float> offsets;
    } expected[] = {{"M-4138", 4, 23.0f, {-9, -3, 3, 9}},
                    {"M-4320", 4, 29.0f, {-12, -6, 6, 12}},
                    {"M-4322", 6, 35.0f, {-15, -9, -3, 3, 9, 15}}};
    for (const auto& e : expected) {
        CAPTURE(e.article);
        const PlateSpec* plate = catalog->find(e.article);
        REQUIRE(plate != nullptr);
        CHECK(plate->id == e.article);
        CHECK(plate->article == std::optional<std::string>(e.article));
        CHECK(plate->group == "straight");
        CHECK(plate->straight());
        CHECK(plate->holes() == e.holes);
        CHECK(plate->overallLength() == doctest::Approx(e.length));
        const std::vector<float> offsets = plate->holeOffsets();
        REQUIRE(offsets.size() == e.offsets.size());
        for (std::size_t i = 0; i < offsets.size(); ++i) {
            CHECK(offsets[i] == doctest::Approx(e.offsets[i]));
        }
        CHECK(plate->thickness == doctest::Approx(1.0f));
        CHECK(plate->ringOuterDiameter == doctest::Approx(5.0f));
        CHECK(plate->holeDiameter == doctest::Approx(2.1f));
        CHECK(plate->countersinkDiameter == doctest::Approx(3.6f));
        CHECK(plate->barWidth == doctest::Approx(2.0f));
        CHECK_FALSE(plate->description.empty());
    }
    CHECK(catalog->find("M-0000") == nullptr);
    CHECK(catalog->rings().end.ports.size() == 1);
    CHECK(catalog->rings().middle.ports.size() == 2);
    CHECK(catalog->rings().angle.ports.size() == 2);
}

TEST_CASE("a user's catalog is read with the built-in rings")
{
    Expected<Catalog> catalog = Catalog::fromFile(test::writeCatalogFile("user.json", userCatalog()));
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    REQUIRE(catalog->plates().size() == 1);
    const PlateSpec& plate = catalog->plates().front();
    CHECK(plate.id == "X-3");
    CHECK(plate.holes() == 3);
    CHECK(plate.overallLength() == doctest::Approx(20.0f));
    CHECK(plate.holeOffsets() == std::vector<float>{-7.5f, -0.5f, 7.5f});
    CHECK(catalog->rings().middle.ports.size() == 2);
}

TEST_CASE("bad user catalogs give a message naming the file and the problem")
{
    const struct {
        const char* file;
        std::string text;
        const char* problem;
    } cases[] = {
        {"bad_json.json", "{\"format_version\": 1, \"plates\": [", "not valid JSON"},
        {"no_plates.json", "{\"format_version\": 1}", "'plates'"},
        {"no_version.json", "{\"plates\": []}", "format_version"},
        {"future.json",
         userCatalog(R"("thickness": 1.0, "ring_outer_diameter": 5.0, "hole_diameter": 2.1,
            "countersink_diameter": 3.6, "bar_width": 2.0)",
                     "7"),
         "format_version 7"},
        {"missing_field.json", userCatalog(R"("thickness": 1.0, "ring_outer_diameter": 5.0,
            "hole_diameter": 2.1, "countersink_diameter": 3.6)"),
         "missing field 'bar_width'"},
        {"negative.json", userCatalog(R"("thickness": -1.0, "ring_outer_diameter": 5.0, "hole_diameter": 2.1,
            "countersink_diameter": 3.6, "bar_width": 2.0)"),
         "'thickness' must be a positive number"},
        {"text_field.json", userCatalog(R"("thickness": "thin", "ring_outer_diameter": 5.0,
            "hole_diameter": 2.1, "countersink_diameter": 3.6, "bar_width": 2.0)"),
         "'thickness'"},
        {"thick.json", userCatalog(R"("thickness": 1.5, "ring_outer_diameter": 5.0, "hole_diameter": 2.1,
            "countersink_diameter": 3.6, "bar_width": 2.0)"),
         "differ from the ring elements"},
        {"twice.json", R"({"format_version": 1, "plates": [
            {"article": "A", "description": "a", "pitches": [6], "thickness": 1, "ring_outer_diameter": 5,
             "hole_diameter": 2.1, "countersink_diameter": 3.6, "bar_width": 2},
            {"article": "A", "description": "a", "pitches": [6], "thickness": 1, "ring_outer_diameter": 5,
             "hole_diameter": 2.1, "countersink_diameter": 3.6, "bar_width": 2}]})",
         "listed twice"},
        {"short_pitch.json", R"({"format_version": 1, "plates": [
            {"article": "A", "description": "a", "pitches": [4], "thickness": 1, "ring_outer_diameter": 5,
             "hole_diameter": 2.1, "countersink_diameter": 3.6, "bar_width": 2}]})",
         "larger than the ring"},
    };
    for (const auto& c : cases) {
        test::checkRefused(c.file, c.text, c.problem);
    }
    Expected<Catalog> missing = Catalog::fromFile("/nonexistent/plates.json");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().find("/nonexistent/plates.json") != std::string::npos);
}

TEST_CASE("ring OBJ text reads back as the same ring")
{
    Expected<Catalog> catalog = Catalog::builtin();
    REQUIRE_MESSAGE(catalog.ok(), catalog.error());
    const RingElement& ring = catalog->rings().middle;
    Expected<RingElement> again = parseRingObj(ringObjText(ring, "round trip"), "round trip");
    REQUIRE_MESSAGE(again.ok(), again.error());
    CHECK(again->mesh.triangles == ring.mesh.triangles);
    REQUIRE(again->mesh.positions.size() == ring.mesh.positions.size());
    for (std::size_t i = 0; i < ring.mesh.positions.size(); ++i) {
        CHECK(glm::length(again->mesh.positions[i] - ring.mesh.positions[i]) < 1e-5f);
    }
    REQUIRE(again->ports.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) {
        CHECK(again->ports[k].name == ring.ports[k].name);
        CHECK(again->ports[k].direction == ring.ports[k].direction);
        CHECK(again->ports[k].loop == ring.ports[k].loop);
    }
    CHECK(portDirection("port_+x") == glm::vec3(1, 0, 0));
    CHECK(portName({0, 0, -1}) == "port_-z");
    CHECK_FALSE(portDirection("port_x").has_value());
    // A port off the axes (a shaped plate's bar) is named by its angle from +X toward +Z.
    CHECK(portName(glm::normalize(glm::vec3(1, 0, 1))) == "port_45deg");
    CHECK(portName(glm::normalize(glm::vec3(-5, 0, -3))) == "port_-149.0362deg");
    const std::optional<glm::vec3> diagonal = portDirection("port_-149.0362deg");
    REQUIRE(diagonal.has_value());
    CHECK(glm::length(*diagonal - glm::normalize(glm::vec3(-5, 0, -3))) < 1e-5f);
    for (const char* bad : {"port_deg", "port_200deg", "port_4x5deg", "port_45", "port_+45deg "}) {
        CAPTURE(bad);
        CHECK_FALSE(portDirection(bad).has_value());
    }
}

TEST_CASE("broken ring OBJs are reported, not crashed on")
{
    const std::string vertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    const struct {
        std::string text;
        const char* problem;
    } cases[] = {
        {"", "missing or empty"},
        {vertices + "f 1 2 3\n", "at least one port"},
        {vertices + "f 1 2 3\no port_-z\ng port_-z\nl 1 2 3\n", "four vertices"},
        {vertices + "f 1 2 3\no side\ng side\nl 1 2 3 4\n", "'side'"},
        {vertices + "f 1 2 9\no port_-z\ng port_-z\nl 1 2 3 4\n", "face 1 refers to vertex 9"},
        {vertices + "f 1 2 3\no port_-z\ng port_-z\nl 1 2 3 7\n", "line 'port_-z' refers to vertex 7"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        Expected<RingElement> ring = parseRingObj(c.text, "broken.obj");
        REQUIRE_FALSE(ring.ok());
        CHECK(ring.error().find("broken.obj") != std::string::npos);
        CHECK_MESSAGE(ring.error().find(c.problem) != std::string::npos, ring.error());
    }
}

TEST_CASE("a catalog that is a device is refused unread, naming the file")
{
    // Read through the guarded reader: /dev/zero's bytes never end.
    Expected<Catalog> device = Catalog::fromFile("/dev/zero");
    REQUIRE_FALSE(device.ok());
    CHECK_MESSAGE(device.error().find("plate catalog: cannot read '/dev/zero'") != std::string::npos,
                  device.error());
}
