// The PLATE MODEL list as pure logic: the catalog's plates in their groups and
// order, and each plate's icon, whose bars, rings and nodes are its layout's
// scaled into the icon's box with +x to the right and +y up, so L4-left and
// L4-right are told apart.
#include <doctest/doctest.h>

#include <algorithm>

#include "app/window/detail/plate_groups.h"
#include "app/window/detail/plate_icon_shape.h"
#include "app_fixtures.h"

namespace platefit {
namespace {

PlateSpec straightPlate(const std::string& id, std::vector<float> pitches)
{
    PlateSpec plate;
    plate.id = id;
    plate.article = id;
    plate.layout = straightLayout(pitches);
    plate.pitches = std::move(pitches);
    return plate;
}

PlateSpec shapedPlate(const std::string& id, const std::string& group, PlateLayout layout)
{
    PlateSpec plate;
    plate.id = id;
    plate.group = group;
    plate.layout = std::move(layout);
    return plate;
}

// An L of four holes: three along +x, the fourth up (+y) from the last.
PlateLayout lLayout() { return {{{-6, -3}, {0, -3}, {6, -3}, {6, 3}}, {}, {{0, 1}, {1, 2}, {2, 3}}}; }

// A Y of five holes round a junction without a hole (vertex 5).
PlateLayout yLayout()
{
    return {
        {{-12, 0}, {-6, 0}, {5, 4}, {5, -4}, {10, 8}}, {{0, 0}}, {{0, 1}, {1, 5}, {5, 2}, {5, 3}, {2, 4}}};
}

std::vector<std::string> ids(const PlateGroup& group)
{
    std::vector<std::string> names;
    for (const PlateSpec* plate : group.plates) {
        names.push_back(plate->id);
    }
    return names;
}

} // namespace

TEST_CASE("the plate list groups plates straight, L, T/Y/X, curved, then any other, each only with a plate")
{
    const std::vector<PlateSpec> plates{
        shapedPlate("orbit8", "curved", {}),      shapedPlate("Y5", "T/Y/X", yLayout()),
        straightPlate("M-4138", {6, 6, 6}),       shapedPlate("L4-left", "L", lLayout()),
        shapedPlate("odd", "mesh", {}),           shapedPlate("L4-right", "L", mirroredLayout(lLayout())),
        straightPlate("M-4322", {6, 6, 6, 6, 6}),
    };
    const std::vector<PlateGroup> groups = plateGroups(plates);
    REQUIRE(groups.size() == 5);
    CHECK(groups[0].name == "straight");
    CHECK(groups[0].title == "Straight");
    CHECK(ids(groups[0]) == std::vector<std::string>{"M-4138", "M-4322"}); // catalog order within a group
    CHECK(groups[1].name == "L");
    CHECK(ids(groups[1]) == std::vector<std::string>{"L4-left", "L4-right"});
    CHECK(groups[2].name == "T/Y/X");
    CHECK(groups[3].name == "curved");
    CHECK(groups[4].name == "mesh"); // a user's own group comes last, under its own name
    CHECK(groups[4].title == "mesh");
    CHECK(groups[0].plates[0] == &plates[2]); // points into the catalog's plates

    // No plate of a group: no group. The built-in catalog's straight plates are one group.
    const std::vector<PlateGroup> only = plateGroups({plates[3], plates[5]});
    REQUIRE(only.size() == 1);
    CHECK(only[0].name == "L");
    auto catalog = test::builtinCatalog();
    const std::vector<PlateGroup> builtin = plateGroups(catalog->plates());
    REQUIRE_FALSE(builtin.empty());
    CHECK(builtin[0].name == "straight");
    std::size_t listed = 0;
    for (const PlateGroup& group : builtin) {
        listed += group.plates.size();
    }
    CHECK(listed == catalog->plates().size());
    CHECK(plateGroups({}).empty());
}

TEST_CASE("a plate's icon is its layout to scale: bars between its holes and nodes, +x right, +y up")
{
    const PlateSpec plate = shapedPlate("Y5", "T/Y/X", yLayout());
    const float scale = 2.5f; // pixels per mm
    const glm::vec2 box(120.0f, 60.0f);
    const PlateIconShape shape = plateIconShape(plate, box, scale);
    REQUIRE(shape.rings.size() == plate.layout.holes.size());
    REQUIRE(shape.nodes.size() == plate.layout.nodes.size());
    REQUIRE(shape.bars.size() == plate.layout.bars.size());

    // Every vertex lands where its layout position says, relative to the first hole.
    auto pixelOf = [&](int v) {
        return v < plate.holes() ? shape.rings[std::size_t(v)].centre
                                 : shape.nodes[std::size_t(v - plate.holes())].centre;
    };
    const glm::vec2 origin = pixelOf(0);
    for (int v = 0; v < plate.layout.vertices(); ++v) {
        const glm::vec2 mm = plate.layout.vertex(v) - plate.layout.vertex(0);
        const glm::vec2 expected = origin + scale * glm::vec2(mm.x, -mm.y);
        CHECK(glm::distance(pixelOf(v), expected) < 1e-4f);
    }
    for (std::size_t i = 0; i < shape.bars.size(); ++i) {
        const auto [a, b] = plate.layout.bars[i];
        CHECK(glm::distance(shape.bars[i].from, pixelOf(a)) < 1e-4f);
        CHECK(glm::distance(shape.bars[i].to, pixelOf(b)) < 1e-4f);
        CHECK(shape.bars[i].width == doctest::Approx(plate.barWidth * scale));
    }
    for (const PlateIconShape::Ring& ring : shape.rings) {
        CHECK(ring.outer == doctest::Approx(0.5f * plate.ringOuterDiameter * scale));
        CHECK(ring.countersink == doctest::Approx(0.5f * plate.countersinkDiameter * scale));
        CHECK(ring.hole == doctest::Approx(0.5f * plate.holeDiameter * scale));
        CHECK(ring.hole < ring.countersink);
        CHECK(ring.countersink < ring.outer);
    }
    CHECK(shape.nodes[0].radius > 0.5f * plate.barWidth * scale); // a node shows where its bars meet

    // The picture is centred in its box: its rings reach as far left as right, as far up as down.
    glm::vec2 low(1e9f), high(-1e9f);
    for (const PlateIconShape::Ring& ring : shape.rings) {
        low = glm::min(low, ring.centre - glm::vec2(ring.outer));
        high = glm::max(high, ring.centre + glm::vec2(ring.outer));
    }
    for (const PlateIconShape::Node& node : shape.nodes) {
        low = glm::min(low, node.centre - glm::vec2(node.radius));
        high = glm::max(high, node.centre + glm::vec2(node.radius));
    }
    CHECK(low.x == doctest::Approx(box.x - high.x));
    CHECK(low.y == doctest::Approx(box.y - high.y));
    CHECK((high - low).x == doctest::Approx(plateExtent(plate).size().x * scale));
    CHECK((high - low).y == doctest::Approx(plateExtent(plate).size().y * scale));
}

TEST_CASE("the icons of L4-left and L4-right are mirror images: the short arm up on one, down on the other")
{
    const PlateSpec left = shapedPlate("L4-left", "L", lLayout());
    const PlateSpec right = shapedPlate("L4-right", "L", mirroredLayout(lLayout()));
    const glm::vec2 box(120.0f, 60.0f);
    const PlateIconShape a = plateIconShape(left, box, 3.0f);
    const PlateIconShape b = plateIconShape(right, box, 3.0f);
    REQUIRE(a.rings.size() == 4);
    REQUIRE(b.rings.size() == 4);
    // The layout's +y is up: the fourth hole is above the row on the left plate's icon.
    CHECK(a.rings[3].centre.y < a.rings[2].centre.y);
    CHECK(b.rings[3].centre.y > b.rings[2].centre.y);
    CHECK(a.rings[0].centre.x < a.rings[2].centre.x); // +x to the right
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(b.rings[i].centre.x == doctest::Approx(a.rings[i].centre.x));
        CHECK(b.rings[i].centre.y == doctest::Approx(box.y - a.rings[i].centre.y));
    }
}

TEST_CASE("a straight plate's icon is a row of rings on the box's middle; one scale fits every plate")
{
    const PlateSpec longest = straightPlate("M-4322", {6, 6, 6, 6, 6});
    const PlateSpec shortest = straightPlate("M-4138", {6, 6, 6});
    const PlateSpec tall = shapedPlate("Y5", "T/Y/X", yLayout());
    const glm::vec2 box(116.0f, 55.0f);
    const float scale = iconScale({&longest, &shortest, &tall}, box);
    for (const PlateSpec* plate : {&longest, &shortest, &tall}) {
        const glm::vec2 size = plateExtent(*plate).size() * scale;
        CHECK(size.x <= box.x + 1e-3f);
        CHECK(size.y <= box.y + 1e-3f);
    }
    // The plate that limits the scale fills the box one way.
    float largest = 1e9f;
    for (const PlateSpec* plate : {&longest, &shortest, &tall}) {
        const glm::vec2 size = plateExtent(*plate).size();
        largest = std::min({largest, box.x / size.x, box.y / size.y});
    }
    CHECK(scale == doctest::Approx(largest));
    CHECK(plateExtent(longest).size().x == doctest::Approx(longest.overallLength()));

    const PlateIconShape shape = plateIconShape(longest, glm::vec2(box.x, 20.0f), scale);
    REQUIRE(shape.rings.size() == 6);
    CHECK(shape.nodes.empty());
    CHECK(shape.bars.size() == 5);
    for (std::size_t i = 0; i < shape.rings.size(); ++i) {
        CHECK(shape.rings[i].centre.y == doctest::Approx(10.0f));
        if (i > 0) {
            CHECK(shape.rings[i].centre.x - shape.rings[i - 1].centre.x == doctest::Approx(6.0f * scale));
        }
    }
    CHECK(iconScale({}, box) > 0.0f); // nothing to fit: any scale, not a division by zero
}

} // namespace platefit
