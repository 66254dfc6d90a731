// Fragment rows of the benchmark (see bench_fragments.h).
#include "cli/bench/detail/bench_fragments.h"

#include <algorithm>
#include <numeric>

#include "cli/bench/detail/bench_queries.h"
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

// The mesh with the piece's triangles on vertices of their own (copies
// appended), so that it is a piece apart from the rest; triangles keep their
// indices.
TriMesh separated(const TriMesh& mesh, const Fragment& piece)
{
    TriMesh apart = mesh;
    std::vector<std::uint32_t> copyOf(mesh.positions.size(), ~0u);
    for (const std::uint32_t t : piece.triangles) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& copy = copyOf[mesh.triangles[t][k]];
            if (copy == ~0u) {
                copy = std::uint32_t(apart.positions.size());
                apart.positions.push_back(mesh.positions[mesh.triangles[t][k]]);
                apart.normals.push_back(mesh.normals[mesh.triangles[t][k]]);
            }
            apart.triangles[t][k] = copy;
        }
    }
    return apart;
}

// A move of the piece as the viewer makes it (a new placement of the bone in
// pieces) against what it cost before (the posed mesh and its whole BVH), and
// the queries on the bone so moved.
Status benchMove(const TriMesh& mesh, const std::vector<Fragment>& pieces, int runs, Timings& timings)
{
    const auto apart = std::make_shared<const TriMesh>(separated(mesh, pieces[1]));
    // Each run turns the piece a degree further, so no run repeats the last.
    const auto poseAt = [&](int run) {
        return FragmentPose{2, std::uint32_t(pieces[1].triangles.size()),
                            motionFromAngles({0.0, 8.0 + run, 0.0}, {0.0, 4.0, 0.0}, pieces[1].centre)};
    };
    for (int run = 0; run < runs; ++run) {
        const Stopwatch clock;
        const FragmentPose pose = poseAt(run);
        auto posed = posedMesh(*apart, pieces, std::span(&pose, 1));
        if (!posed) {
            return Error{posed.error()};
        }
        if (auto rebuilt = Surface::build(std::make_shared<const TriMesh>(std::move(*posed))); !rebuilt) {
            return Error{rebuilt.error()};
        }
        timings.add(rebuildRow, clock.elapsedMs());
    }
    const auto whole = Surface::build(apart);
    if (!whole) {
        return Error{whole.error()};
    }
    std::shared_ptr<const Surface> moved;
    for (int run = 0; run < runs; ++run) {
        const Stopwatch clock;
        const FragmentPose pose = poseAt(run);
        auto built = posedSurface(**whole, pieces, std::span(&pose, 1));
        if (!built) {
            return Error{built.error()};
        }
        timings.add(piecesRow, clock.elapsedMs());
        moved = *built;
    }
    // A move takes microseconds: many of them, for a steady median.
    for (int run = 0; run < 20 * runs; ++run) {
        const Stopwatch clock;
        const FragmentPose pose = poseAt(run);
        auto placed = posedSurface(*moved, pieces, std::span(&pose, 1));
        if (!placed) {
            return Error{placed.error()};
        }
        timings.add(moveRow, clock.elapsedMs());
        moved = *placed;
        const Stopwatch copy;
        const TriMesh copied = moved->mesh();
        timings.add(meshCopyRow, copy.elapsedMs());
    }
    benchQueries(*moved, " (2 pieces, one moved)", runs, timings);
    return Done{};
}

} // namespace

Status benchFragments(const Surface& surface, const std::vector<Placement>& placements, int runs,
                      Timings& timings)
{
    const TriMesh& mesh = surface.mesh();
    const std::vector<Fragment> pieces = splitNear(mesh, placements.front().centre, kFragmentTriangles);
    if (Status moved = benchMove(mesh, pieces, runs, timings); !moved) {
        return fail("the benchmark's fragment move failed: " + moved.error());
    }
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
