// Engraving a template's label into its side wall (see wall_label.h).
#include "planning/template/wall_label.h"

#include <algorithm>
#include <cmath>

#include "mesh/polygon_triangulation.h"
#include "planning/template/seven_segment.h"

namespace platefit {

namespace {

// The wall laid flat is sheared up along it by this (mm per mm), so that no
// two strokes' corners are level (a cut from one to the outline would run
// through the other's), while its foot stays one straight line.
constexpr float kFlatShear = 0.0173f;

// Corners a to a + count of the loop (round its end), their wall straight
// along `along` (unit, in the base plane), lowest `height` above the base.
struct Stretch {
    std::size_t a = 0;
    std::size_t count = 0;
    glm::vec3 along{0.0f};
    float height = 0.0f;
    std::vector<float> x; // each corner's distance along `along` from the first
};

class WallStretches {
public:
    WallStretches(const TriMesh& mesh, const std::vector<std::uint32_t>& loop,
                  const std::vector<std::uint32_t>& below, const glm::vec3& up, float baseLevel)
        : m_mesh(mesh), m_loop(loop), m_below(below), m_up(up), m_baseLevel(baseLevel)
    {
    }

    // Of the shortest stretches from each corner at least `length` long whose
    // corners run forward along it within kLabelStraightnessMm of it, the
    // tallest that is at least `height` tall.
    std::optional<Stretch> tallest(float length, float height) const
    {
        const std::size_t n = m_loop.size();
        std::optional<Stretch> best;
        for (std::size_t a = 0; a < n; ++a) {
            for (std::size_t count = 1; count < n / 2; ++count) {
                const glm::vec3 chord = base(a + count) - base(a);
                if (glm::length(chord) < length) {
                    continue;
                }
                auto stretch = straight(a, count, glm::normalize(chord));
                if (stretch && stretch->height >= height && (!best || stretch->height > best->height)) {
                    best = std::move(stretch);
                }
                break;
            }
        }
        return best;
    }

    glm::vec3 base(std::size_t i) const { return m_mesh.positions[m_below[i % m_loop.size()]]; }

    float wallHeight(std::size_t i) const
    {
        return glm::dot(m_mesh.positions[m_loop[i % m_loop.size()]], m_up) - m_baseLevel;
    }

    std::optional<Stretch> straight(std::size_t a, std::size_t count, const glm::vec3& along) const
    {
        Stretch stretch{a, count, along, wallHeight(a), {0.0f}};
        const glm::vec3 side = glm::cross(m_up, along);
        for (std::size_t i = 1; i <= count; ++i) {
            const glm::vec3 w = base(a + i) - base(a);
            const float x = glm::dot(w, along);
            if (!(x > stretch.x.back()) || std::abs(glm::dot(w, side)) > kLabelStraightnessMm) {
                return std::nullopt;
            }
            stretch.x.push_back(x);
            stretch.height = std::min(stretch.height, wallHeight(a + i));
        }
        return stretch;
    }

private:
    const TriMesh& m_mesh;
    const std::vector<std::uint32_t>& m_loop;
    const std::vector<std::uint32_t>& m_below;
    glm::vec3 m_up;
    float m_baseLevel;
};

} // namespace

std::optional<WallLabel> engraveLabel(TriMesh& mesh, const std::vector<std::uint32_t>& loop,
                                      const std::vector<std::uint32_t>& below, std::size_t wallFirst,
                                      const glm::vec3& up, float baseLevel, const std::string& text,
                                      LabelLayout layout)
{
    const std::vector<SegmentRect> strokes = sevenSegmentText(text);
    const float width = sevenSegmentWidth(text);
    const WallStretches walls(mesh, loop, below, up, baseLevel);
    const auto stretch = walls.tallest(width + 2.0f * kLabelClearanceMm,
                                       kDigitHeightMm + kLabelClearanceMm + kLabelTopClearanceMm);
    if (strokes.empty() || !stretch) {
        return std::nullopt;
    }
    const std::size_t n = loop.size();
    // A point of the stretch's wall, x along it from its first corner and y up from the base.
    auto onWall = [&](glm::vec2 p) {
        const auto after = std::upper_bound(stretch->x.begin() + 1, stretch->x.end() - 1, p.x);
        const std::size_t i = std::size_t(after - stretch->x.begin()) - 1;
        const float t = (p.x - stretch->x[i]) / (stretch->x[i + 1] - stretch->x[i]);
        return glm::mix(walls.base(stretch->a + i), walls.base(stretch->a + i + 1), t) + p.y * up;
    };
    // The text centred along the stretch and in the band it keeps clear.
    const glm::vec2 start(0.5f * (stretch->x.back() - width),
                          kLabelClearanceMm + 0.5f * (stretch->height - kLabelClearanceMm -
                                                      kLabelTopClearanceMm - kDigitHeightMm));
    const glm::vec3 outward = glm::normalize(glm::cross(stretch->along, up));
    const std::size_t positionsBefore = mesh.positions.size();
    // The stretch's wall's corners laid flat (along it, up from the base),
    // each with its vertex in the mesh.
    std::vector<glm::vec3> flat;
    std::vector<std::uint32_t> vertexOf;
    auto flatCorner = [&](glm::vec2 p, std::uint32_t vertex) {
        flat.push_back({p.y + kFlatShear * p.x, 0.0f, p.x});
        vertexOf.push_back(vertex);
        return std::uint32_t(flat.size() - 1);
    };
    std::vector<std::vector<std::uint32_t>> holes;
    std::vector<glm::uvec3> pockets;
    for (const SegmentRect& stroke : strokes) {
        // Clockwise seen from outside, as a hole in the wall runs.
        const glm::vec2 lo = start + stroke.min, hi = start + stroke.max;
        std::vector<std::uint32_t> rim, floor, hole;
        for (const glm::vec2 corner : {lo, glm::vec2(lo.x, hi.y), hi, glm::vec2(hi.x, lo.y)}) {
            const glm::vec3 p = onWall(corner);
            rim.push_back(std::uint32_t(mesh.positions.size()));
            hole.push_back(flatCorner(corner, rim.back()));
            mesh.positions.push_back(p);
            floor.push_back(std::uint32_t(mesh.positions.size()));
            mesh.positions.push_back(p - kLabelDepthMm * outward);
        }
        for (std::size_t k = 0; k < 4; ++k) {
            const std::size_t j = (k + 1) % 4;
            pockets.push_back({rim[j], rim[k], floor[k]});
            pockets.push_back({rim[j], floor[k], floor[j]});
        }
        pockets.push_back({floor[0], floor[3], floor[2]});
        pockets.push_back({floor[0], floor[2], floor[1]});
        holes.push_back(std::move(hole));
    }
    // The stretch's wall, counter-clockwise seen from outside: along its top
    // backward, then along its foot.
    std::vector<std::uint32_t> outline;
    for (std::size_t i = 0; i <= stretch->count; ++i) {
        const std::size_t back = stretch->count - i;
        outline.push_back(
            flatCorner({stretch->x[back], walls.wallHeight(stretch->a + back)}, loop[(stretch->a + back) % n]));
    }
    for (std::size_t i = 0; i <= stretch->count; ++i) {
        outline.push_back(flatCorner({stretch->x[i], 0.0f}, below[(stretch->a + i) % n]));
    }
    std::vector<glm::uvec3> wall;
    if (layout == LabelLayout::LaidFlat) {
        const PolygonWithHolesSplit split = triangulatePolygonWithHoles(flat, outline, holes, wall);
        if (split.holeOutside || !split.earsOnly) {
            mesh.positions.resize(positionsBefore);
            return std::nullopt;
        }
        for (glm::uvec3& triangle : wall) {
            triangle = {vertexOf[triangle.x], vertexOf[triangle.y], vertexOf[triangle.z]};
        }
    } else {
        auto inMesh = [&](std::vector<std::uint32_t> corners) {
            for (std::uint32_t& corner : corners) {
                corner = vertexOf[corner];
            }
            return corners;
        };
        std::vector<std::vector<std::uint32_t>> rims;
        for (const auto& hole : holes) {
            rims.push_back(inMesh(hole));
        }
        const PolygonWithHolesSplit split = triangulatePolygonWithHoles(mesh.positions, inMesh(outline), rims, wall);
        if (split.holeOutside || !split.earsOnly) {
            mesh.positions.resize(positionsBefore);
            return std::nullopt;
        }
    }
    std::vector<bool> replaced(mesh.triangles.size(), false);
    for (std::size_t i = 0; i < stretch->count; ++i) {
        const std::size_t edge = (stretch->a + i) % n;
        replaced[wallFirst + 2 * edge] = replaced[wallFirst + 2 * edge + 1] = true;
    }
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (!replaced[t]) {
            mesh.triangles[kept++] = mesh.triangles[t];
        }
    }
    mesh.triangles.resize(kept);
    WallLabel label{text, outward, strokes.size(), mesh.triangles.size(), 0};
    mesh.triangles.insert(mesh.triangles.end(), wall.begin(), wall.end());
    mesh.triangles.insert(mesh.triangles.end(), pockets.begin(), pockets.end());
    label.end = mesh.triangles.size();
    return label;
}

} // namespace platefit
