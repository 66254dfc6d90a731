// Welding a triangle soup: one vertex per distinct position (by its bits, -0
// as +0), numbered by first use. An STL soup repeats each position about six
// times; a 6.4 M-triangle file has 19 M corners to look up in a table too large
// for any cache. So each table slot holds the position's bits beside its index
// (one cache miss a lookup, not two), and the slots of the next corners are
// fetched while the current one is resolved (the misses overlap instead of
// adding up).
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "geometry/page_prefault.h"
#include "geometry/tri_mesh.h"

namespace platefit {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct Slot {
    std::uint32_t x = 0, y = 0, z = 0;
    std::uint32_t index = kNone; // kNone: empty
};
static_assert(sizeof(Slot) == 16, "four slots to a cache line");

struct Key {
    std::uint32_t x, y, z;
    std::uint64_t hash;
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
            if (slot.x == key.x && slot.y == key.y && slot.z == key.z) {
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

} // namespace

std::size_t weldIdenticalPositions(TriMesh& mesh)
{
    // About six corners to a position in a soup; the table grows if there are more.
    PositionTable table(mesh.positions.size() / 4 + 16);
    std::vector<std::uint32_t> remap; // position -> welded vertex (a shared index is looked up once)
    reservePrefaulted(remap, mesh.positions.size());
    remap.assign(mesh.positions.size(), kNone);
    const std::size_t count = 3 * mesh.triangles.size();
    const auto corner = [&mesh](std::size_t c) -> std::uint32_t& {
        return mesh.triangles[c / 3][int(c % 3)];
    };
    // Keys of the corners ahead, their slots already on their way to the cache.
    constexpr std::size_t kAhead = 16;
    std::array<Key, kAhead> ahead{};
    const auto fetch = [&](std::size_t c) {
        ahead[c % kAhead] = keyOf(mesh.positions[corner(c)]);
        table.prefetch(ahead[c % kAhead]);
    };
    for (std::size_t c = 0; c < std::min(kAhead, count); ++c) {
        fetch(c);
    }
    for (std::size_t c = 0; c < count; ++c) {
        const Key key = ahead[c % kAhead];
        if (c + kAhead < count) {
            fetch(c + kAhead);
        }
        std::uint32_t& target = remap[corner(c)];
        if (target == kNone) {
            target = table.insert(key, mesh.positions[corner(c)]);
        }
        corner(c) = target;
    }
    std::vector<glm::vec3> positions = table.release();
    const std::size_t removed = mesh.positions.size() - positions.size();
    mesh.positions = std::move(positions);
    mesh.normals.clear();
    return removed;
}

} // namespace platefit
