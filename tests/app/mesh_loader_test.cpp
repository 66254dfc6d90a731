// The viewer's surface files opened on a worker, without a window: the bone
// it delivers is the file's, its progress reaches 1, a bad file is an error
// naming the file and the problem, and only the latest request comes out.
#include <doctest/doctest.h>

#include "app/model/mesh_loader.h"
#include "app_fixtures.h"
#include "mesh/mesh_io.h"
#include "support/test_files.h"

namespace platefit {
namespace {

SurfaceSource surfaceFile(const std::filesystem::path& path) { return SurfaceSource{path}; }

} // namespace

TEST_CASE("the mesh loader delivers the file's bone, its progress at 1")
{
    const auto folder = test::scratchDir("mesh_loader");
    const auto plane = test::writePlane(folder);
    auto written = readStl(plane);
    REQUIRE(written.ok());
    MeshLoader loader(loadMeshJob);
    CHECK_FALSE(loader.outstanding());
    loader.start(surfaceFile(plane));
    CHECK(loader.outstanding());
    loader.waitIdle();
    const std::optional<TaskProgress::Reading> reached = loader.progress();
    REQUIRE(reached.has_value());
    CHECK(reached->stage == "loading");
    CHECK(reached->fraction == 1.0);
    std::optional<Expected<Bone>> loaded = loader.poll();
    REQUIRE(loaded.has_value());
    REQUIRE_MESSAGE(loaded->ok(), loaded->error());
    const Bone& bone = **loaded;
    CHECK(bone.source.path == plane);
    REQUIRE(bone.surface != nullptr); // ready to pick and plan on
    CHECK(bone.mesh().triangles.size() == written->triangles.size());
    CHECK_FALSE(bone.hash.empty());
    CHECK_FALSE(loader.outstanding());
    CHECK_FALSE(loader.progress().has_value());
}

TEST_CASE("a bad surface file comes back as an error naming the file and the problem")
{
    const auto folder = test::scratchDir("mesh_loader_bad");
    const auto broken = folder / "broken.stl";
    test::writeBytes(broken, "solid x\nfacet normal 0 0 1\nouter loop\n");
    MeshLoader loader(loadMeshJob);
    loader.start(surfaceFile(broken));
    loader.waitIdle();
    std::optional<Expected<Bone>> loaded = loader.poll();
    REQUIRE(loaded.has_value());
    REQUIRE_FALSE(loaded->ok());
    const std::string& message = loaded->error();
    INFO(message);
    CHECK(message.find(broken.string()) != std::string::npos);
    CHECK(message.size() > broken.string().size() + 10); // and what is wrong with it

    loader.start(surfaceFile(folder / "missing.obj"));
    loader.waitIdle();
    loaded = loader.poll();
    REQUIRE(loaded.has_value());
    REQUIRE_FALSE(loaded->ok());
    CHECK(loaded->error().find("missing.obj") != std::string::npos);
}

TEST_CASE("a newer request supersedes the one before: only its bone comes out")
{
    const auto folder = test::scratchDir("mesh_loader_newer");
    const auto plane = test::writePlane(folder);
    const auto broken = folder / "broken.stl";
    test::writeBytes(broken, "not an stl");
    MeshLoader loader(loadMeshJob);
    loader.start(surfaceFile(broken));
    loader.start(surfaceFile(plane));
    loader.waitIdle();
    std::optional<Expected<Bone>> loaded = loader.poll();
    REQUIRE(loaded.has_value());
    REQUIRE(loaded->ok());
    CHECK((*loaded)->source.path == plane);
    CHECK_FALSE(loader.poll().has_value());

    loader.start(surfaceFile(plane));
    loader.drop(); // a dropped request never comes out
    loader.waitIdle();
    CHECK_FALSE(loader.poll().has_value());
    CHECK_FALSE(loader.outstanding());
}

} // namespace platefit
