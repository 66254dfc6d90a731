// Welding while triangles arrive: each corner becomes the index of the one
// vertex with its position (by its bits, -0 as +0), vertices numbered by first
// use; each vertex's normal is summed as its triangles arrive. A reader feeds
// its triangles straight in, so a 6.4 M-triangle STL never exists as a soup
// of 19 M positions (230 MB of fresh memory) before it is welded; weld
// (tri_mesh.h) feeds a mesh's triangles the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

class Welder {
public:
    // expectedTriangles sizes the tables (they grow when there are more);
    // joinedTriangles makes room for those of the welders joined to this one
    // (finishInOrder), so that the join does not move the arrays.
    explicit Welder(std::size_t expectedTriangles, std::size_t joinedTriangles = 0);
    Welder(Welder&&) noexcept;
    Welder& operator=(Welder&&) noexcept;
    ~Welder();

    void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
    {
        m_block[m_filled++] = a;
        m_block[m_filled++] = b;
        m_block[m_filled++] = c;
        if (m_filled == m_block.size()) {
            flush();
        }
    }

    // The welded mesh (the welder is used up).
    WeldedMesh finish();

    // The corners the welders were given, one welder after another, welded as
    // one welder given them all would (vertices numbered by first use; a
    // vertex's normal sums the sums of the welders that used it, the same to
    // rounding). So the shares of a soup are welded at once on several
    // threads, then joined; the joining is split between the threads too.
    static WeldedMesh finishInOrder(std::vector<Welder>&& welders);

private:
    class Impl;
    void flush();

    // Corners wait here in small blocks, so that the table slots of the corners
    // ahead can be fetched while the current one is resolved.
    static constexpr std::size_t kBlockCorners = 3 * 1024;
    std::vector<glm::vec3> m_block;
    std::size_t m_filled = 0;
    std::unique_ptr<Impl> m_impl;
};

} // namespace platefit
