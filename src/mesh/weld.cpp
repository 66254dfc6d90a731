// Welding (welder.h); the tables and why they are fast: weld_tables.h.
#include "mesh/detail/welder.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

#include "core/page_prefault.h"
#include "core/parallel_shares.h"
#include "mesh/detail/weld_tables.h"

namespace platefit {

using weld_tables::Key;
using weld_tables::keyOf;
using weld_tables::kNone;
using weld_tables::lookUpAhead;
using weld_tables::PositionTable;
using weld_tables::RecentPositions;

namespace {

// A block's corner whose vertex the large table is still to give (the low bits
// number the block's misses); vertex indices stay below it (limits.h).
constexpr std::uint32_t kPending = 0x80000000u;

// Below this many items a step of the join is not worth a thread of its own.
constexpr std::size_t kMinItemsPerShare = 50000;

// A closed surface has about half as many vertices as triangles.
std::size_t likelyVertices(std::size_t triangles) { return triangles / 2 + 16; }

// f(i) for every i in [0, count), split between the cores.
template <class Job> void forAllSplit(std::size_t count, const Job& f)
{
    const std::size_t shares = sharesFor(count, kMinItemsPerShare);
    runShares(shares, [&](std::size_t k) {
        for (std::size_t i = shareStart(count, k, shares); i < shareStart(count, k + 1, shares); ++i) {
            f(i);
        }
    });
}

} // namespace

class Welder::Impl {
public:
    Impl(std::size_t expectedTriangles, std::size_t joinedTriangles)
        : table(likelyVertices(expectedTriangles), likelyVertices(expectedTriangles + joinedTriangles))
    {
        reservePrefaulted(triangles, expectedTriangles + joinedTriangles);
        reservePrefaulted(normalSums, likelyVertices(expectedTriangles + joinedTriangles));
    }

    // The corners' vertices, appended to the triangles three by three. First
    // each corner is looked up among the recent positions; the first corner of
    // a position not there stands for the others in the block (a pending
    // entry). Then only those first corners go to the large table, their slots
    // fetched ahead, in corner order (so vertices stay numbered by first use).
    void weld(const glm::vec3* corners, std::size_t count)
    {
        found.resize(count);
        misses.clear();
        missCorners.clear();
        for (std::size_t c = 0; c < count; ++c) {
            const Key key = keyOf(corners[c]);
            const std::uint32_t known = recent.find(key);
            if (known != kNone) {
                found[c] = known;
                continue;
            }
            found[c] = kPending | std::uint32_t(misses.size());
            recent.remember(key, found[c]);
            misses.push_back(key);
            missCorners.push_back(std::uint32_t(c)); // the corner whose position is added
        }
        missVertices.resize(misses.size());
        // The estimate of the vertices can be short (a share of a file has
        // those of its edge too): the arrays grow, but never a page at a time.
        table.makeRoom(misses.size());
        growPrefaulted(normalSums, misses.size());
        growPrefaulted(triangles, count / 3);
        lookUpAhead(
            table, misses.size(), [&](std::size_t m) { return misses[m]; },
            [&](std::size_t m, const Key& key) {
                missVertices[m] = table.insert(key, corners[missCorners[m]]);
                recent.remember(key, missVertices[m]);
            });
        for (std::size_t c = 0; c < count; ++c) {
            if (found[c] & kPending) {
                found[c] = missVertices[found[c] & ~kPending];
            }
        }
        // The corners' positions are at hand here, and the sums of vertices just
        // used are in the cache: the normals cost little now, and a pass of
        // their own afterwards (a cache miss a corner on a large mesh).
        normalSums.resize(table.size());
        for (std::size_t c = 0; c + 2 < count; c += 3) {
            const glm::uvec3 triangle{found[c], found[c + 1], found[c + 2]};
            triangles.push_back(triangle);
            const glm::vec3 n = doubleAreaVector(corners[c], corners[c + 1], corners[c + 2]);
            smallestDoubleArea = std::min(smallestDoubleArea, glm::length(n));
            for (int k = 0; k < 3; ++k) {
                normalSums[triangle[k]] += n;
            }
        }
    }

    PositionTable table;
    RecentPositions recent;
    std::vector<glm::uvec3> triangles;
    std::vector<glm::vec3> normalSums; // a vertex's triangles' area vectors, added in triangle order
    float smallestDoubleArea = std::numeric_limits<float>::infinity();
    std::vector<std::uint32_t> found;        // the block's corners' vertices, or kPending | their miss
    std::vector<Key> misses;                 // the block's positions not among the recent ones
    std::vector<std::uint32_t> missCorners;  // the first corner of each
    std::vector<std::uint32_t> missVertices; // their vertices
};

Welder::Welder(std::size_t expectedTriangles, std::size_t joinedTriangles)
    : m_block(kBlockCorners), m_impl(std::make_unique<Impl>(expectedTriangles, joinedTriangles))
{
}

Welder::Welder(Welder&&) noexcept = default;
Welder& Welder::operator=(Welder&&) noexcept = default;
Welder::~Welder() = default;

void Welder::flush()
{
    m_impl->weld(m_block.data(), m_filled);
    m_filled = 0;
}

WeldedMesh Welder::finish()
{
    std::vector<Welder> one;
    one.push_back(std::move(*this));
    return finishInOrder(std::move(one));
}

namespace {

// Where a later share's positions were first used, when by an earlier share:
// their vertices in the joined mesh, kNone for the share's new positions.
// Looked up on every core at once (the tables are only read).
std::vector<std::uint32_t> earlierUses(const std::vector<glm::vec3>& own,
                                       const std::vector<const PositionTable*>& earlierTables,
                                       const std::vector<std::vector<std::uint32_t>>& joinedVertex)
{
    std::vector<std::uint32_t> vertex(own.size(), kNone);
    const std::size_t count = own.size();
    const std::size_t shares = sharesFor(count, kMinItemsPerShare);
    for (std::size_t earlier = 0; earlier < earlierTables.size(); ++earlier) {
        const PositionTable& table = *earlierTables[earlier];
        runShares(shares, [&](std::size_t k) {
            const std::size_t begin = shareStart(count, k, shares);
            lookUpAhead(
                table, shareStart(count, k + 1, shares) - begin,
                [&](std::size_t i) { return keyOf(own[begin + i]); },
                [&](std::size_t i, const Key& key) {
                    std::uint32_t& v = vertex[begin + i];
                    if (v == kNone) {
                        const std::uint32_t there = table.find(key);
                        // The first share's vertices keep their numbers.
                        v = there == kNone || earlier == 0 ? there : joinedVertex[earlier][there];
                    }
                });
        });
    }
    return vertex;
}

// The share's new positions appended (numbered in its order), and each of its
// vertices' normal sums added to the joined vertex's; vertex becomes the
// joined vertex of each. Every core takes a run, its new positions numbered on
// from where those of the runs before end.
void addShareVertices(std::vector<std::uint32_t>& vertex, const std::vector<glm::vec3>& own,
                      const std::vector<glm::vec3>& ownSums, std::vector<glm::vec3>& positions,
                      std::vector<glm::vec3>& normalSums)
{
    const std::size_t count = own.size();
    const std::size_t shares = sharesFor(count, kMinItemsPerShare);
    const auto run = [&](std::size_t k) {
        return std::pair(vertex.begin() + std::ptrdiff_t(shareStart(count, k, shares)),
                         vertex.begin() + std::ptrdiff_t(shareStart(count, k + 1, shares)));
    };
    std::vector<std::size_t> firstNew(shares + 1, 0);
    firstNew[0] = positions.size();
    runShares(shares, [&](std::size_t k) {
        const auto [begin, end] = run(k);
        firstNew[k + 1] = static_cast<std::size_t>(std::count(begin, end, kNone));
    });
    std::partial_sum(firstNew.begin(), firstNew.end(), firstNew.begin());
    positions.resize(firstNew.back());
    normalSums.resize(firstNew.back());
    runShares(shares, [&](std::size_t k) {
        std::size_t next = firstNew[k];
        const std::size_t end = shareStart(count, k + 1, shares);
        for (std::size_t i = shareStart(count, k, shares); i < end; ++i) {
            constexpr std::size_t kAhead = 16; // the sums of the vertices shared are far apart
            if (i + kAhead < end && vertex[i + kAhead] != kNone) {
                __builtin_prefetch(&normalSums[vertex[i + kAhead]], 1);
            }
            if (vertex[i] == kNone) {
                vertex[i] = static_cast<std::uint32_t>(next);
                positions[next] = own[i];
                normalSums[next++] = ownSums[i];
            } else {
                normalSums[vertex[i]] += ownSums[i];
            }
        }
    });
}

} // namespace

// The later shares join the first one by one: their positions first used by
// an earlier share take that vertex, the others are numbered on in the
// share's order; then its triangles are renumbered (on every core).
WeldedMesh Welder::finishInOrder(std::vector<Welder>&& welders)
{
    for (Welder& welder : welders) {
        welder.flush();
    }
    Impl& first = *welders.front().m_impl;
    WeldedMesh welded;
    welded.extent.bounds = first.table.bounds();
    welded.extent.smallestDoubleArea = first.smallestDoubleArea;
    std::vector<glm::vec3> positions = first.table.release();
    std::vector<glm::vec3>& normals = first.normalSums;
    std::vector<glm::uvec3>& triangles = first.triangles;
    std::vector<const PositionTable*> earlierTables{&first.table};
    // Each later share's vertices in the joined mesh (the first share's are its own).
    std::vector<std::vector<std::uint32_t>> joinedVertex(welders.size());
    for (std::size_t share = 1; share < welders.size(); ++share) {
        const Impl& later = *welders[share].m_impl;
        std::vector<std::uint32_t>& vertex = joinedVertex[share];
        vertex = earlierUses(later.table.positions(), earlierTables, joinedVertex);
        addShareVertices(vertex, later.table.positions(), later.normalSums, positions, normals);
        const std::size_t before = triangles.size();
        triangles.resize(before + later.triangles.size());
        forAllSplit(later.triangles.size(), [&](std::size_t t) {
            const glm::uvec3& local = later.triangles[t];
            triangles[before + t] = {vertex[local.x], vertex[local.y], vertex[local.z]};
        });
        welded.extent.bounds.include(later.table.bounds());
        welded.extent.smallestDoubleArea =
            std::min(welded.extent.smallestDoubleArea, later.smallestDoubleArea);
        earlierTables.push_back(&later.table);
    }
    if (positions.empty()) {
        welded.extent.bounds = Box{};
    }
    forAllSplit(normals.size(), [&](std::size_t v) { normals[v] = unitOrUp(normals[v]); });
    welded.mesh.positions = std::move(positions);
    welded.mesh.triangles = std::move(triangles);
    welded.mesh.normals = std::move(normals);
    return welded;
}

WeldedMesh weld(const TriMesh& mesh)
{
    Welder welder(mesh.triangles.size());
    for (const glm::uvec3& t : mesh.triangles) {
        welder.add(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    }
    return welder.finish();
}

std::size_t weldIdenticalPositions(TriMesh& mesh)
{
    const std::size_t before = mesh.positions.size();
    mesh = weld(mesh).mesh;
    return before - mesh.positions.size();
}

} // namespace platefit
