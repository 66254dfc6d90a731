// What the STL readers share (stl_reader.cpp: the format and binary files;
// stl_ascii_reader.cpp: ASCII files); for the mesh room only.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "core/expected.h"
#include "core/page_prefault.h"
#include "mesh/detail/welder.h"
#include "mesh/tri_mesh.h"

namespace platefit::stl_reading {

enum class StlCorners {
    AsInFile, // three fresh positions a triangle
    Welded,   // welded as they are read
};

// Collects the file's triangles, skipping those with a NaN or infinite
// coordinate: as a soup (three fresh positions each), or welded as they arrive.
class TriangleCollector {
public:
    // joinedTriangles: room for those of the collectors joined to this one (finishInOrder).
    TriangleCollector(std::size_t expectedTriangles, StlCorners corners, std::size_t joinedTriangles = 0)
    {
        if (corners == StlCorners::Welded) {
            m_welder.emplace(expectedTriangles, joinedTriangles);
        } else {
            reservePrefaulted(m_soup.positions, 3 * expectedTriangles);
            reservePrefaulted(m_soup.triangles, expectedTriangles);
        }
    }

    void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
    {
        for (const glm::vec3& p : {a, b, c}) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                ++m_nonFinite;
                return;
            }
        }
        if (m_welder) {
            m_welder->add(a, b, c);
            return;
        }
        const auto base = static_cast<std::uint32_t>(m_soup.positions.size());
        m_soup.positions.insert(m_soup.positions.end(), {a, b, c});
        m_soup.triangles.push_back({base, base + 1, base + 2});
    }

    // The triangles the welding collectors collected, one after another.
    static WeldedMesh finishInOrder(std::vector<TriangleCollector>& collected, std::size_t* nonFiniteDropped)
    {
        std::vector<Welder> welders;
        std::size_t nonFinite = 0;
        for (TriangleCollector& collector : collected) {
            nonFinite += collector.m_nonFinite;
            welders.push_back(std::move(*collector.m_welder));
        }
        if (nonFiniteDropped) {
            *nonFiniteDropped = nonFinite;
        }
        return Welder::finishInOrder(std::move(welders));
    }

    // A soup's extent is not known (it is not looked at).
    WeldedMesh finish(std::size_t* nonFiniteDropped)
    {
        if (nonFiniteDropped) {
            *nonFiniteDropped = m_nonFinite;
        }
        return m_welder ? m_welder->finish() : WeldedMesh{std::move(m_soup), {}};
    }

private:
    std::optional<Welder> m_welder;
    TriMesh m_soup;
    std::size_t m_nonFinite = 0;
};

// Text has no control bytes but whitespace; a binary STL's triangle count
// (byte 83 is zero below 16 million triangles) and floats always do.
bool looksLikeText(std::string_view bytes);

// Whether the first word is "solid" (in any case).
bool startsWithSolid(std::string_view bytes);

// The triangles of an ASCII STL's text; every message names the file.
Expected<WeldedMesh> parseAsciiStl(std::string_view text, const std::filesystem::path& path,
                                   StlCorners corners, std::size_t* nonFiniteDropped);

} // namespace platefit::stl_reading
