// Welding while triangles arrive: each corner becomes the index of the one
// vertex with its position (by its bits, -0 as +0), vertices numbered by first
// use. A reader feeds its triangles straight in, so a 6.4 M-triangle STL never
// exists as a soup of 19 M positions (230 MB of fresh memory) before it is
// welded; weldIdenticalPositions (tri_mesh.h) feeds a mesh's triangles the same way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/tri_mesh.h"

namespace platefit {

class Welder {
public:
    // expectedVertices sizes the tables (they grow when there are more).
    explicit Welder(std::size_t expectedTriangles, std::size_t expectedVertices);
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

    // The corners `later` was given, welded after these (as if they had been
    // added here): its vertices that these corners have too are shared, the
    // others numbered on in the order `later` first used them. Two halves of
    // a soup welded at once on two threads, then joined, weld as the whole.
    void append(Welder&& later);

    // The welded mesh (no normals).
    TriMesh finish();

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
