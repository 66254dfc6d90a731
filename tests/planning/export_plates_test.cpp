// Plates built on every thread and handed on in plan order (buildPlatesInOrder)
// and written as they come (PlatesWriter), on a sphere: each plate is the one
// its plan entry asks for, a plate built already is used as it is, a failure
// of the taker stops the build, and no file appears when no plate is built.
#include <doctest/doctest.h>

#include <stdexcept>

#include "mesh/mesh_io.h"
#include "planning/pipeline/export_plates.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

constexpr float kRadius = 50.0f;

std::shared_ptr<const Surface> sphere()
{
    return Surface::build(std::make_shared<const TriMesh>(test::sphereMesh(kRadius, 6))).value();
}

// Plate i above the sphere's +Z pole, aimed i * 20 degrees round it; an M-4322
// when i is even, an M-4138 when odd, and an article the catalog lacks at `unknown`.
std::vector<ExportPlate> platesAroundThePole(int count, int unknown = -1)
{
    std::vector<ExportPlate> plates;
    for (int i = 0; i < count; ++i) {
        const float angle = glm::radians(20.0f * float(i));
        PlannedPlate planned;
        planned.id = i == unknown ? "M-0000" : (i % 2 == 0 ? "M-4322" : "M-4138");
        planned.centre = {0.0f, 0.0f, kRadius + 2.0f};
        planned.direction = {std::cos(angle), std::sin(angle), 0.0f};
        planned.kept = true;
        plates.push_back({planned, nullptr});
    }
    return plates;
}

} // namespace

TEST_CASE("plates are handed on in plan order, each the one its entry asks for, a built one as it is")
{
    const Catalog catalog = Catalog::builtin().value();
    const auto bone = sphere();
    std::vector<ExportPlate> plates = platesAroundThePole(24, 5);
    const auto builtAlready =
        std::make_shared<const PlateGeometry>(computePlate(*bone, catalog, plates[3].planned, true));
    plates[3].built = builtAlready;
    std::vector<BuiltPlate> taken;
    const Status status =
        buildPlatesInOrder(*bone, catalog, plates, {}, PlateParts::ShellOnly, [&](BuiltPlate&& plate) {
            taken.push_back(std::move(plate));
            return Status(Done{});
        });
    REQUIRE(status.ok());
    REQUIRE(taken.size() == plates.size());
    for (std::size_t i = 0; i < taken.size(); ++i) {
        CAPTURE(i);
        CHECK(taken[i].number == i + 1);
        CHECK(taken[i].planned.id == plates[i].planned.id);
        CHECK(taken[i].planned.direction == plates[i].planned.direction);
        REQUIRE(taken[i].geometry != nullptr);
        CHECK(taken[i].ok() == (i != 5));
    }
    CHECK(taken[3].geometry == builtAlready);
    CHECK(taken[5].geometry->problem.find("M-0000") != std::string::npos);
    // Each shell is the one built alone for its entry, vertex for vertex, and
    // only the shell was asked for.
    for (const std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{23}}) {
        CAPTURE(i);
        const PlateGeometry alone = computePlate(*bone, catalog, plates[i].planned, true);
        REQUIRE(alone.implant.has_value());
        REQUIRE(taken[i].ok());
        CHECK(taken[i].geometry->implant->shell.positions == alone.implant->shell.positions);
        CHECK(taken[i].geometry->implant->shell.triangles == alone.implant->shell.triangles);
        CHECK_FALSE(taken[i].geometry->fit.has_value());
    }
}

TEST_CASE("a failure of the taker stops the build and is returned; an exception comes out")
{
    const Catalog catalog = Catalog::builtin().value();
    const auto bone = sphere();
    const std::vector<ExportPlate> plates = platesAroundThePole(40);
    std::size_t calls = 0;
    const Status status =
        buildPlatesInOrder(*bone, catalog, plates, {}, PlateParts::ShellOnly, [&](BuiltPlate&& plate) {
            ++calls;
            return plate.number == 3 ? Status(fail("the disk is full")) : Status(Done{});
        });
    REQUIRE_FALSE(status.ok());
    CHECK(status.error() == "the disk is full");
    CHECK(calls == 3);

    calls = 0;
    CHECK_THROWS_AS((void)buildPlatesInOrder(*bone, catalog, plates, {}, PlateParts::ShellOnly,
                                             [&](BuiltPlate&&) -> Status {
                                                 if (++calls == 2) {
                                                     throw std::runtime_error("out of memory");
                                                 }
                                                 return Done{};
                                             }),
                    std::runtime_error);
    CHECK(calls == 2);
}

TEST_CASE("plates written as they come: one file of those built, or none when none could be")
{
    const Catalog catalog = Catalog::builtin().value();
    const auto bone = sphere();
    const auto dir = test::scratchDir("plates_writer");
    const std::vector<BuiltPlate> built = buildPlates(*bone, catalog, platesAroundThePole(6, 2));

    PlatesWriter writer({dir / "plates.stl"});
    for (const BuiltPlate& plate : built) {
        REQUIRE(writer.add(plate).ok());
        CHECK_FALSE(std::filesystem::exists(dir / "plates.stl")); // whole, at finish
    }
    const auto result = writer.finish();
    REQUIRE(result.ok());
    CHECK(result->platesWritten == 5);
    REQUIRE(result->failed.size() == 1);
    CHECK(result->failed[0].number == 3);
    std::size_t triangles = 0;
    for (const BuiltPlate& plate : built) {
        triangles += plate.ok() ? plate.geometry->implant->shell.triangles.size() : 0;
    }
    CHECK(result->triangles == triangles);
    const auto read = readStl(dir / "plates.stl");
    REQUIRE(read.ok());
    CHECK(read->triangles.size() == triangles);

    PlatesWriter nothing({dir / "none.stl"});
    REQUIRE(nothing.add(built[2]).ok());
    const auto none = nothing.finish();
    REQUIRE(none.ok());
    CHECK(none->platesWritten == 0);
    CHECK(none->failed.size() == 1);
    CHECK(none->written.empty());
    CHECK_FALSE(std::filesystem::exists(dir / "none.stl"));
}
