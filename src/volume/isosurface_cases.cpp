// Derivation of the marching-cubes cases from the corner signs (see the header).
#include "volume/detail/isosurface_cases.h"

#include <stdexcept>

#include <glm/glm.hpp>

namespace platefit {

namespace {

glm::vec3 cornerPosition(int c) { return glm::vec3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)); }

bool sharesFace(const CellEdges& edges, int a, int b)
{
    // All four end corners agree on one coordinate bit.
    for (int axis = 0; axis < 3; ++axis) {
        const int bit = 1 << axis;
        const int first = edges.corners[a][0] & bit;
        bool same = true;
        for (int k = 0; k < 2; ++k) {
            same = same && (edges.corners[a][k] & bit) == first && (edges.corners[b][k] & bit) == first;
        }
        if (same) {
            return true;
        }
    }
    return false;
}

} // namespace

CaseTable::CaseTable()
{
    std::array<std::array<int, 8>, 8> edgeOf{};
    for (int axis = 0; axis < 3; ++axis) {
        for (int k = 0; k < 4; ++k) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const int from = ((k & 1) << u) | ((k >> 1) << v);
            const int to = from | (1 << axis);
            const int e = axis * 4 + k;
            m_edges.corners[e] = {std::uint8_t(from), std::uint8_t(to)};
            edgeOf[from][to] = edgeOf[to][from] = e;
        }
    }
    for (int code = 0; code < 256; ++code) {
        const auto inside = [code](int c) { return ((code >> c) & 1) != 0; };
        std::array<int, 12> next;
        next.fill(-1);
        for (int axis = 0; axis < 3; ++axis) {
            for (int side = 0; side < 2; ++side) {
                const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                std::array<int, 4> q;
                const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
                for (int i = 0; i < 4; ++i) {
                    q[i] = (side << axis) | (uv[i][0] << u) | (uv[i][1] << v);
                }
                glm::vec3 faceNormal(0.0f);
                faceNormal[axis] = side ? 1.0f : -1.0f;
                // Crossed face edges i (from q[i] to q[i+1]).
                std::vector<std::array<int, 3>> segments; // edge a, edge b, reference corner
                std::vector<int> crossed;
                for (int i = 0; i < 4; ++i) {
                    if (inside(q[i]) != inside(q[(i + 1) % 4])) {
                        crossed.push_back(i);
                    }
                }
                if (crossed.size() == 2) {
                    const int a = crossed[0], b = crossed[1];
                    // Adjacent face edges cut off the corner between them.
                    const int reference = b == a + 1 ? q[b] : (a == 0 && b == 3) ? q[0] : -1;
                    segments.push_back({a, b, reference});
                } else if (crossed.size() == 4) {
                    for (int i = 0; i < 4; ++i) {
                        if (inside(q[i])) {
                            segments.push_back({(i + 3) % 4, i, q[i]});
                        }
                    }
                }
                for (const auto& [fa, fb, ref] : segments) {
                    int ea = edgeOf[q[fa]][q[(fa + 1) % 4]];
                    int eb = edgeOf[q[fb]][q[(fb + 1) % 4]];
                    const glm::vec3 pa = 0.5f * (cornerPosition(m_edges.corners[ea][0]) +
                                                 cornerPosition(m_edges.corners[ea][1]));
                    const glm::vec3 pb = 0.5f * (cornerPosition(m_edges.corners[eb][0]) +
                                                 cornerPosition(m_edges.corners[eb][1]));
                    int reference = ref;
                    if (reference < 0) {
                        for (int i = 0; i < 4 && reference < 0; ++i) {
                            reference = inside(q[i]) ? q[i] : -1;
                        }
                    }
                    // The outside must lie to the left of a -> b seen from outside the cell.
                    const glm::vec3 left = glm::cross(faceNormal, pb - pa);
                    const float toward = glm::dot(left, cornerPosition(reference) - 0.5f * (pa + pb));
                    if ((toward > 0.0f) == inside(reference)) {
                        std::swap(ea, eb);
                    }
                    if (next[ea] != -1) {
                        throw std::logic_error("case table: two segments leave one edge");
                    }
                    next[ea] = eb;
                }
            }
        }
        CellCase& cell = m_cases[std::size_t(code)];
        std::array<bool, 12> used{};
        for (int start = 0; start < 12; ++start) {
            if (next[start] < 0 || used[start]) {
                continue;
            }
            std::vector<std::uint8_t> loop;
            for (int e = start; !used[e]; e = next[e]) {
                if (next[e] < 0) {
                    throw std::logic_error("case table: an open loop");
                }
                used[e] = true;
                loop.push_back(std::uint8_t(e));
            }
            const int n = int(loop.size());
            int fan = -1;
            for (int s = 0; s < n && fan < 0; ++s) {
                bool clear = true;
                for (int i = 2; i < n - 1; ++i) {
                    clear = clear && !sharesFace(m_edges, loop[s], loop[(s + i) % n]);
                }
                fan = clear ? s : -1;
            }
            if (fan >= 0) {
                for (int i = 1; i + 1 < n; ++i) {
                    cell.triangles.push_back({loop[fan], loop[(fan + i) % n], loop[(fan + i + 1) % n]});
                }
            } else {
                const std::uint8_t centre = std::uint8_t(12 + cell.centredLoops.size());
                for (int i = 0; i < n; ++i) {
                    cell.triangles.push_back({centre, loop[i], loop[(i + 1) % n]});
                }
                cell.centredLoops.push_back(loop);
            }
        }
    }
}

} // namespace platefit
