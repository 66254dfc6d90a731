// Union-find over 0..n-1 with path halving: the connected pieces of a mesh, both
// for the shell checks and for keeping the largest piece of an isosurface.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace platefit {

class DisjointSets {
public:
    explicit DisjointSets(std::size_t count) : m_parent(count)
    {
        std::iota(m_parent.begin(), m_parent.end(), 0u);
    }

    std::uint32_t find(std::uint32_t i)
    {
        while (m_parent[i] != i) {
            m_parent[i] = m_parent[m_parent[i]];
            i = m_parent[i];
        }
        return i;
    }
    // The smaller root becomes the parent, so a set's root is its smallest member.
    void unite(std::uint32_t a, std::uint32_t b)
    {
        const std::uint32_t ra = find(a), rb = find(b);
        if (ra != rb) {
            m_parent[std::max(ra, rb)] = std::min(ra, rb);
        }
    }

private:
    std::vector<std::uint32_t> m_parent;
};

} // namespace platefit
