// Fragment rows of the benchmark (see bench_fragments.h).
#include "cli/bench/detail/bench_fragments.h"

#include <algorithm>
#include <numeric>

#include "core/stopwatch.h"
#include "planning/fragments/fragment_poses.h"
#include "planning/fragments/mirror_alignment.h"
#include "planning/fragments/mirror_plane.h"

namespace platefit {

namespace {

constexpr std::size_t kFragmentTriangles = 20000;

// The bone split in two: the rest, and the triangles nearest `centre` (their
// centroids), as fragments are numbered: the larger first.
std::vector<Fragment> splitNear(const TriMesh& mesh, const glm::vec3& centre, std::size_t count)
{
    std::vector<std::uint32_t> order(mesh.triangles.size());
    std::iota(order.begin(), order.end(), 0u);
    const auto distance = [&](std::uint32_t t) {
        const glm::uvec3& tri = mesh.triangles[t];
        return glm::length((mesh.positions[tri.x] + mesh.positions[tri.y] + mesh.positions[tri.z]) / 3.0f -
                           centre);
    };
    count = std::min(count, order.size() / 2);
    std::nth_element(order.begin(), order.begin() + std::ptrdiff_t(count), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return distance(a) < distance(b); });
    Fragment near, rest;
    near.triangles.assign(order.begin(), order.begin() + std::ptrdiff_t(count));
    rest.triangles.assign(order.begin() + std::ptrdiff_t(count), order.end());
    std::vector<Fragment> pieces{rest, near};
    for (Fragment& piece : pieces) {
        std::sort(piece.triangles.begin(), piece.triangles.end());
        for (const std::uint32_t t : piece.triangles) {
            piece.centre += glm::dvec3(mesh.positions[mesh.triangles[t].x]);
        }
        piece.centre /= double(std::max<std::size_t>(1, piece.triangles.size()));
    }
    return pieces;
}

} // namespace

Status benchFragments(const Surface& surface, const std::vector<Placement>& placements, int runs,
                      Timings& timings)
{
    const TriMesh& mesh = surface.mesh();
    std::optional<MirrorPlane> plane;
    for (int run = 0; run < runs; ++run) {
        const Stopwatch clock;
        auto found = findMirrorPlane(surface);
        if (!found) {
            return fail("the benchmark's mirror plane failed: " + found.error());
        }
        timings.add(mirrorPlaneRow, clock.elapsedMs());
        plane = found->plane;
    }
    const std::vector<Fragment> pieces = splitNear(mesh, placements.front().centre, kFragmentTriangles);
    const FragmentPose displaced{2, std::uint32_t(pieces[1].triangles.size()),
                                 motionFromAngles({0.0, 8.0, 0.0}, {0.0, 4.0, 0.0}, pieces[1].centre)};
    const auto posed = posedMesh(mesh, pieces, std::span(&displaced, 1));
    if (!posed) {
        return Error{posed.error()};
    }
    for (int run = 0; run < runs; ++run) {
        const Stopwatch clock;
        const auto aligned = alignToMirror(*posed, pieces, 1, *plane);
        if (!aligned) {
            return fail("the benchmark's alignment failed: " + aligned.error());
        }
        timings.add(alignMirrorRow, clock.elapsedMs());
    }
    return Done{};
}

} // namespace platefit
