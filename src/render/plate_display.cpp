// A built plate's gap colours, span strips and screw axes. The nearest
// underside vertex is found on a grid of 1 mm cells: a plate has a few thousand
// vertices, and this runs on every upload of a new shell.
#include "render/plate_display.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_map>

#include "planning/plate/plate_centreline.h"

namespace platefit {

namespace {

constexpr float kCell = 1.0f; // mm: about a plate's thickness, so a top vertex finds its underside close by

struct CellHash {
    std::size_t operator()(const glm::ivec3& c) const
    {
        return std::size_t(c.x) * 73856093u ^ std::size_t(c.y) * 19349663u ^ std::size_t(c.z) * 83492791u;
    }
};

glm::ivec3 cellOf(const glm::vec3& p) { return glm::ivec3(glm::floor(p / kCell)); }

// The underside vertices by cell, for the nearest one to any point.
class UndersideGrid {
public:
    UndersideGrid(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& vertices)
        : m_positions(positions)
    {
        for (const std::uint32_t v : vertices) {
            m_cells[cellOf(positions[v])].push_back(v);
        }
    }

    // Searches cubes of cells ever wider around p: every point within r cells
    // of p lies in the cube of radius r, so once the best is that close, it is the nearest.
    std::optional<std::uint32_t> nearest(const glm::vec3& p) const
    {
        if (m_cells.empty()) {
            return std::nullopt;
        }
        const glm::ivec3 centre = cellOf(p);
        std::optional<std::uint32_t> best;
        float bestDistance = std::numeric_limits<float>::max();
        for (int r = 0; r < 1000; ++r) {
            for (int x = -r; x <= r; ++x) {
                for (int y = -r; y <= r; ++y) {
                    for (int z = -r; z <= r; ++z) {
                        if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != r) {
                            continue; // the inner cells were searched already
                        }
                        const auto cell = m_cells.find(centre + glm::ivec3(x, y, z));
                        if (cell == m_cells.end()) {
                            continue;
                        }
                        for (const std::uint32_t v : cell->second) {
                            const float d = glm::distance(m_positions[v], p);
                            if (d < bestDistance) {
                                bestDistance = d;
                                best = v;
                            }
                        }
                    }
                }
            }
            if (best && bestDistance <= float(r) * kCell) {
                break;
            }
        }
        return best;
    }

private:
    const std::vector<glm::vec3>& m_positions;
    std::unordered_map<glm::ivec3, std::vector<std::uint32_t>, CellHash> m_cells;
};

} // namespace

std::vector<float> shellVertexGaps(const Implant& implant, const Fit& fit)
{
    const std::vector<glm::vec3>& positions = implant.shell.positions;
    std::vector<float> gaps(positions.size(), kGapNotMeasured);
    std::vector<char> measured(positions.size(), 0);
    std::vector<std::uint32_t> underside;
    underside.reserve(fit.gapMap.size());
    for (const GapSample& sample : fit.gapMap) {
        if (sample.vertex < positions.size()) {
            gaps[sample.vertex] = sample.overSpan ? kGapNotMeasured : sample.gapMm;
            measured[sample.vertex] = 1;
            underside.push_back(sample.vertex);
        }
    }
    // A top vertex lies a thickness above its own section's underside vertex (a
    // ring's or a bar's), nearer to it than to any other.
    const UndersideGrid grid(positions, underside);
    for (std::size_t v = 0; v < positions.size(); ++v) {
        if (measured[v]) {
            continue;
        }
        if (const std::optional<std::uint32_t> nearest = grid.nearest(positions[v])) {
            gaps[v] = gaps[*nearest];
        }
    }
    return gaps;
}

std::vector<SpanStrip> spanStrips(const Implant& implant, const Fit& fit, float width)
{
    std::vector<SpanStrip> strips;
    if (implant.centreline.empty()) {
        return strips;
    }
    const auto& centreline = implant.centreline;
    for (const Span& span : fit.spans) {
        const CentrelinePoint from = centrelineAt(centreline, sigmaOfS(centreline, span.fromS));
        const CentrelinePoint to = centrelineAt(centreline, sigmaOfS(centreline, span.toS));
        const glm::vec3 sum = from.n + to.n;
        const float length = glm::length(sum);
        strips.push_back({from.p, to.p, length > 1e-6f ? sum / length : from.n, width});
    }
    return strips;
}

std::vector<ScrewAxis> screwAxes(const Implant& implant, const Fit& fit, float plateThickness)
{
    std::vector<ScrewAxis> axes;
    for (std::size_t i = 0; i < implant.rings.size() && i < fit.rings.size(); ++i) {
        if (const std::optional<float> length = fit.rings[i].screwMm) {
            const ImplantRing& ring = implant.rings[i];
            axes.push_back(
                {ring.centre - plateThickness * ring.screwAxis, ring.centre + *length * ring.screwAxis});
        }
    }
    return axes;
}

} // namespace platefit
