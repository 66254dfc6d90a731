// The tables of the welder (weld.cpp), for the mesh room only. An STL
// soup repeats each position about six times; a 6.4 M-triangle file has 19 M
// corners to look up in a table far too large for any cache. Three things
// keep that fast:
// - a position's earlier corners are nearly always a few triangles back (9 in
//   10 within the last 128 corners of a subdivided or isosurface mesh), so a
//   small table of recent positions answers most corners from the cache;
// - each slot of the large table holds the position's bits beside its index
//   (one cache miss a lookup, not two);
// - the slots of the corners ahead are fetched while the current one is
//   resolved (lookUpAhead: the misses overlap instead of adding up).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/page_prefault.h"
#include "mesh/tri_mesh.h"

namespace platefit::weld_tables {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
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

inline Key keyOf(glm::vec3 p)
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
    // Slots for `expected` positions (more when there are), room for `room`
    // positions in the array (the join adds the later shares' to it).
    PositionTable(std::size_t expected, std::size_t room)
    {
        reservePrefaulted(m_positions, std::max(expected, room));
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
                m_bounds.include(p);
                return slot.index;
            }
            if (key.matches(slot)) {
                return slot.index;
            }
        }
    }

    // The index of the position with this key, or kNone. It reads the slots
    // only, so it still answers once the positions are released.
    std::uint32_t find(const Key& key) const
    {
        for (std::size_t at = key.hash >> m_shift;; at = (at + 1) & m_mask) {
            const Slot& slot = m_slots[at];
            if (slot.index == kNone || key.matches(slot)) {
                return slot.index;
            }
        }
    }

    // Room for `more` positions without moving them again (growPrefaulted).
    void makeRoom(std::size_t more) { growPrefaulted(m_positions, more); }

    std::size_t size() const { return m_positions.size(); }
    // The box of every position added (an empty table's is inverted).
    const Box& bounds() const { return m_bounds; }
    const std::vector<glm::vec3>& positions() const { return m_positions; }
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
    Box m_bounds = Box::none();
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

// resolve(i, keyAt(i)) for every i in [0, count) in order, the slots of the
// keys ahead fetched from `table` while the current one is resolved.
template <class KeyAt, class Resolve>
void lookUpAhead(const PositionTable& table, std::size_t count, const KeyAt& keyAt, const Resolve& resolve)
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
        resolve(i, key);
    }
}

} // namespace platefit::weld_tables
