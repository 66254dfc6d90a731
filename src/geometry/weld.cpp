// Welding (welder.h). An STL soup repeats each position about six times; a
// 6.4 M-triangle file has 19 M corners to look up in a table far too large for
// any cache. Three things keep that fast:
// - a position's earlier corners are nearly always a few triangles back (9 in
//   10 within the last 128 corners of a subdivided or isosurface mesh), so a
//   small table of recent positions answers most corners from the cache;
// - each slot of the large table holds the position's bits beside its index
//   (one cache miss a lookup, not two);
// - the slots of the corners ahead are fetched while the current one is
//   resolved (the misses overlap instead of adding up).
#include "geometry/welder.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>

#include "geometry/page_prefault.h"

namespace platefit {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// A block's corner whose vertex the large table is still to give (the low bits
// number the block's misses); vertex indices stay below it (limits.h).
constexpr std::uint32_t kPending = 0x80000000u;

struct Slot {
    std::uint32_t x = 0, y = 0, z = 0;
    std::uint32_t index = kNone; // kNone: empty
};
static_assert(sizeof(Slot) == 16, "four slots to a cache line");

struct Key {
    std::uint32_t x, y, z;
    std::uint64_t hash;

    bool matches(const Slot& slot) const { return slot.x == x && slot.y == y && slot.z == z; }
};

Key keyOf(glm::vec3 p)
{
    p += glm::vec3(0.0f); // -0 and +0 are the same point
    Key key;
    std::memcpy(&key.x, &p.x, 4);
    std::memcpy(&key.y, &p.y, 4);
    std::memcpy(&key.z, &p.z, 4);
    // Mix all 96 bits; the top bits of the product index the table.
    std::uint64_t h = (std::uint64_t{key.x} | std::uint64_t{key.y} << 32) * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) ^ (std::uint64_t{key.z} * 0xC2B2AE3D27D4EB4Full);
    key.hash = h * 0x165667B19E3779F9ull;
    return key;
}

// The distinct positions in order of first insertion, found through an
// open-addressing table (linear probing, power-of-two size, at most half full).
class PositionTable {
public:
    explicit PositionTable(std::size_t expected)
    {
        reservePrefaulted(m_positions, expected);
        resize(std::bit_ceil(std::max<std::size_t>(2 * expected, 64)));
    }

    void prefetch(const Key& key) const { __builtin_prefetch(&m_slots[key.hash >> m_shift], 1); }

    // The index of the position with this key, added (as p) if it is new.
    std::uint32_t insert(const Key& key, const glm::vec3& p)
    {
        if (2 * (m_positions.size() + 1) > m_slots.size()) {
            resize(2 * m_slots.size());
        }
        for (std::size_t at = key.hash >> m_shift;; at = (at + 1) & m_mask) {
            Slot& slot = m_slots[at];
            if (slot.index == kNone) {
                slot = {key.x, key.y, key.z, static_cast<std::uint32_t>(m_positions.size())};
                m_positions.push_back(p);
                return slot.index;
            }
            if (key.matches(slot)) {
                return slot.index;
            }
        }
    }

    std::vector<glm::vec3> release() { return std::move(m_positions); }

private:
    void resize(std::size_t size)
    {
        m_slots.clear();
        reservePrefaulted(m_slots, size);
        m_slots.assign(size, Slot{});
        m_mask = size - 1;
        m_shift = 64 - std::countr_zero(size);
        for (std::uint32_t index = 0; index < m_positions.size(); ++index) {
            const Key key = keyOf(m_positions[index]);
            std::size_t at = key.hash >> m_shift;
            while (m_slots[at].index != kNone) {
                at = (at + 1) & m_mask;
            }
            m_slots[at] = {key.x, key.y, key.z, index};
        }
    }

    std::vector<glm::vec3> m_positions;
    std::vector<Slot> m_slots;
    std::size_t m_mask = 0;
    int m_shift = 0;
};

// The positions seen last, one per slot (a newer one with the same slot
// replaces it): 64 KB, within the core's cache.
class RecentPositions {
public:
    std::uint32_t find(const Key& key) const
    {
        const Slot& slot = m_slots[slotOf(key)];
        return key.matches(slot) ? slot.index : kNone;
    }
    void remember(const Key& key, std::uint32_t index)
    {
        m_slots[slotOf(key)] = {key.x, key.y, key.z, index};
    }

private:
    static constexpr std::size_t kSlots = 4096;
    // Bits the large table's index (the top ones) does not use on meshes of any likely size.
    static std::size_t slotOf(const Key& key) { return (key.hash >> 20) & (kSlots - 1); }
    std::vector<Slot> m_slots = std::vector<Slot>(kSlots);
};

} // namespace

class Welder::Impl {
public:
    Impl(std::size_t expectedTriangles, std::size_t expectedVertices) : table(expectedVertices)
    {
        reservePrefaulted(triangles, expectedTriangles);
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
        insertInOrder(
            misses.size(), [&](std::size_t m) { return misses[m]; },
            [&](std::size_t m) { return corners[missCorners[m]]; }, missVertices.data());
        for (std::size_t m = 0; m < misses.size(); ++m) {
            recent.remember(misses[m], missVertices[m]);
        }
        for (std::size_t c = 0; c < count; ++c) {
            if (found[c] & kPending) {
                found[c] = missVertices[found[c] & ~kPending];
            }
        }
        for (std::size_t c = 0; c + 2 < count; c += 3) {
            triangles.push_back({found[c], found[c + 1], found[c + 2]});
        }
    }

    // The vertices of another weld's positions here, added when new.
    std::vector<std::uint32_t> insertAll(const std::vector<glm::vec3>& positions)
    {
        std::vector<std::uint32_t> vertices(positions.size());
        insertInOrder(
            positions.size(), [&](std::size_t i) { return keyOf(positions[i]); },
            [&](std::size_t i) { return positions[i]; }, vertices.data());
        return vertices;
    }

    // vertices[i] = the table's vertex of keyAt(i) (added as positionAt(i) if
    // new), in order of i, the slots of the keys ahead fetched while the
    // current one is resolved (the cache misses overlap instead of adding up).
    template <class KeyAt, class PositionAt>
    void insertInOrder(std::size_t count, const KeyAt& keyAt, const PositionAt& positionAt,
                       std::uint32_t* vertices)
    {
        constexpr std::size_t kAhead = 16;
        std::array<Key, kAhead> ahead{};
        const auto fetch = [&](std::size_t i) {
            ahead[i % kAhead] = keyAt(i);
            table.prefetch(ahead[i % kAhead]);
        };
        for (std::size_t i = 0; i < std::min(kAhead, count); ++i) {
            fetch(i);
        }
        for (std::size_t i = 0; i < count; ++i) {
            const Key key = ahead[i % kAhead];
            if (i + kAhead < count) {
                fetch(i + kAhead);
            }
            vertices[i] = table.insert(key, positionAt(i));
        }
    }

    PositionTable table;
    RecentPositions recent;
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> found;        // the block's corners' vertices, or kPending | their miss
    std::vector<Key> misses;                 // the block's positions not among the recent ones
    std::vector<std::uint32_t> missCorners;  // the first corner of each
    std::vector<std::uint32_t> missVertices; // their vertices
};

Welder::Welder(std::size_t expectedTriangles, std::size_t expectedVertices)
    : m_block(kBlockCorners), m_impl(std::make_unique<Impl>(expectedTriangles, expectedVertices))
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

void Welder::append(Welder&& later)
{
    flush();
    const TriMesh welded = later.finish();
    const std::vector<std::uint32_t> vertices = m_impl->insertAll(welded.positions);
    m_impl->triangles.reserve(m_impl->triangles.size() + welded.triangles.size());
    for (const glm::uvec3& t : welded.triangles) {
        m_impl->triangles.push_back({vertices[t.x], vertices[t.y], vertices[t.z]});
    }
}

TriMesh Welder::finish()
{
    flush();
    TriMesh mesh;
    mesh.positions = m_impl->table.release();
    mesh.triangles = std::move(m_impl->triangles);
    return mesh;
}

std::size_t weldIdenticalPositions(TriMesh& mesh)
{
    const std::size_t before = mesh.positions.size();
    // A closed surface has about half as many vertices as triangles.
    Welder welder(mesh.triangles.size(), std::min(before, mesh.triangles.size() / 2 + 16));
    for (const glm::uvec3& t : mesh.triangles) {
        welder.add(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
    }
    mesh = welder.finish();
    return before - mesh.positions.size();
}

} // namespace platefit
