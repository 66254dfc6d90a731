// The sample skull from Debian's libcgal-demo (extracted at configure time), when present.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "mesh/mesh_topology.h"
#include "volume/isosurface.h"

using namespace platefit;

TEST_CASE("the sample INR skull gives one closed piece of skull size at iso 2.9")
{
    const std::filesystem::path sample = PLATEFIT_SAMPLE_VOLUME;
    if (sample.empty() || !std::filesystem::exists(sample)) {
        MESSAGE("skipped: the sample volume is missing (install libcgal-demo and re-run cmake)");
        return;
    }
    const Expected<Volume> volume = readVolume(sample);
    REQUIRE_MESSAGE(volume.ok(), (volume.ok() ? "" : volume.error()));
    CHECK(volume->dims == glm::ivec3(64));
    CHECK(volume->spacing.x == doctest::Approx(3.94305f));
    CHECK(volume->spacing.z == doctest::Approx(3.65079f));

    const Isosurface s = extractIsosurface(*volume, {2.9f});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(check.closedOutward());
    CHECK(check.components == 1);
    const glm::vec3 size = boundingBox(s.mesh).size();
    const float longest = std::max({size.x, size.y, size.z});
    MESSAGE("sample skull: " << s.mesh.triangles.size() << " triangles, " << s.pieces << " pieces, " << size.x
                             << " x " << size.y << " x " << size.z << " mm");
    CHECK(longest > 180.0f);
    CHECK(longest < 240.0f);
    // A skull is hollow: far less bone than its bounding box.
    CHECK(check.volume < 0.5 * double(size.x) * size.y * size.z);
}
