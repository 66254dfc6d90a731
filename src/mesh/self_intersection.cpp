// Triangles of one mesh that cross each other: a plane-and-interval test of two
// triangles with a tolerance, and a hierarchy of boxes over the shell's runs
// of triangles that hands it only the pairs whose boxes meet.
#include "mesh/self_intersection.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace platefit {

namespace {

// A triangle this flat (the sine of its widest corner) has no plane to speak
// of in float: its corners would lie off the plane computed for it.
constexpr float kFlatSine = 1e-4f;

// The unit normal of a triangle, or zero for a degenerate or flat one. It is
// taken at the widest corner, where the cross product loses the least.
glm::vec3 planeNormal(const Triangle& t)
{
    const glm::vec3 edges[3] = {t[1] - t[0], t[2] - t[1], t[0] - t[2]};
    int longest = 0;
    for (int k = 1; k < 3; ++k) {
        if (glm::dot(edges[k], edges[k]) > glm::dot(edges[longest], edges[longest])) {
            longest = k;
        }
    }
    // The corner opposite the longest edge, between the other two.
    const glm::vec3 u = edges[(longest + 1) % 3], v = edges[(longest + 2) % 3];
    const glm::vec3 n = glm::cross(u, v);
    const float squared = glm::dot(n, n);
    if (!(squared > kFlatSine * kFlatSine * glm::dot(u, u) * glm::dot(v, v))) {
        return glm::vec3(0.0f);
    }
    return n / std::sqrt(squared);
}

// Some corner farther than tolerance on each side of the plane.
bool straddles(const float (&d)[3], float tolerance)
{
    const float lo = std::min({d[0], d[1], d[2]}), hi = std::max({d[0], d[1], d[2]});
    return lo < -tolerance && hi > tolerance;
}

// Where triangle t crosses the plane its corners are at signed distances d
// from: the two edges out of the corner alone on its side.
std::pair<glm::vec3, glm::vec3> crossingSegment(const Triangle& t, const float (&d)[3])
{
    glm::vec3 ends[2];
    int found = 0;
    for (int k = 0; k < 3 && found < 2; ++k) {
        const int next = (k + 1) % 3;
        if ((d[k] < 0.0f) != (d[next] < 0.0f)) {
            const float f = d[k] / (d[k] - d[next]);
            ends[found++] = t[k] + f * (t[next] - t[k]);
        }
    }
    return {ends[0], found == 2 ? ends[1] : ends[0]};
}

std::optional<glm::vec3> crossWithNormals(const Triangle& a, const glm::vec3& na, const Triangle& b,
                                          const glm::vec3& nb, float tolerance)
{
    if (na == glm::vec3(0.0f) || nb == glm::vec3(0.0f)) {
        return std::nullopt;
    }
    // Distances are taken from a corner of the plane's own triangle: the
    // differences of nearby points are exact, whatever their distance from the origin.
    const float db[3] = {glm::dot(na, b[0] - a[0]), glm::dot(na, b[1] - a[0]), glm::dot(na, b[2] - a[0])};
    if (!straddles(db, tolerance)) {
        return std::nullopt;
    }
    const float da[3] = {glm::dot(nb, a[0] - b[0]), glm::dot(nb, a[1] - b[0]), glm::dot(nb, a[2] - b[0])};
    if (!straddles(da, tolerance)) {
        return std::nullopt;
    }
    glm::vec3 line = glm::cross(na, nb);
    const float length = glm::length(line);
    if (!(length > 1e-6f)) {
        return std::nullopt;
    }
    line /= length;
    // Both stretches lie on the line where the planes meet; they cross where they overlap.
    const auto [a0, a1] = crossingSegment(a, da);
    const auto [b0, b1] = crossingSegment(b, db);
    const float ta0 = glm::dot(line, a0 - a[0]), ta1 = glm::dot(line, a1 - a[0]);
    const float tb0 = glm::dot(line, b0 - a[0]), tb1 = glm::dot(line, b1 - a[0]);
    const float lo = std::max(std::min(ta0, ta1), std::min(tb0, tb1));
    const float hi = std::min(std::max(ta0, ta1), std::max(tb0, tb1));
    if (!(hi - lo > tolerance)) {
        return std::nullopt;
    }
    const float middle = 0.5f * (lo + hi);
    const float f = ta1 != ta0 ? std::clamp((middle - ta0) / (ta1 - ta0), 0.0f, 1.0f) : 0.5f;
    return a0 + f * (a1 - a0);
}

Triangle corners(const TriMesh& mesh, std::uint32_t t)
{
    const glm::uvec3& tri = mesh.triangles[t];
    return {mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]};
}

// Without branches: the pairs tested are many and their outcomes random.
bool shareVertex(const glm::uvec3& a, const glm::uvec3& b)
{
    return ((a.x == b.x) | (a.x == b.y) | (a.x == b.z) | (a.y == b.x) | (a.y == b.y) | (a.y == b.z) |
            (a.z == b.x) | (a.z == b.y) | (a.z == b.z)) != 0;
}

bool boxesMeet(const Box& a, const Box& b)
{
    return ((a.min.x <= b.max.x) & (b.min.x <= a.max.x) & (a.min.y <= b.max.y) & (b.min.y <= a.max.y) &
            (a.min.z <= b.max.z) & (b.min.z <= a.max.z)) != 0;
}

// Triangles a leaf of the hierarchy holds at most.
constexpr std::uint32_t kLeafSize = 4;

// The triangles that can be tested, in the shell's order: their mesh index,
// corners' indices, box (grown by the tolerance), the known run each is in
// (-1: none), and their planes, found when first needed (few pairs get so far).
struct Prepared {
    std::vector<std::uint32_t> index;
    std::vector<glm::uvec3> vertices;
    std::vector<Box> boxes;
    std::vector<std::int32_t> known;
    std::vector<glm::vec3> normals;
    std::vector<bool> hasNormal;
};

Prepared prepare(const TriMesh& mesh, float tolerance, const std::vector<TriangleRun>& known)
{
    Prepared prepared;
    const std::size_t count = mesh.triangles.size();
    std::vector<std::int32_t> runOf(count, -1);
    for (std::size_t r = 0; r < known.size(); ++r) {
        const std::size_t end = std::min<std::size_t>(count, std::size_t(known[r].first) + known[r].count);
        for (std::size_t t = known[r].first; t < end; ++t) {
            runOf[t] = std::int32_t(r);
        }
    }
    prepared.index.reserve(count);
    prepared.vertices.reserve(count);
    prepared.boxes.reserve(count);
    prepared.known.reserve(count);
    for (std::uint32_t t = 0; t < count; ++t) {
        const Triangle c = corners(mesh, t);
        Box box{glm::min(glm::min(c[0], c[1]), c[2]), glm::max(glm::max(c[0], c[1]), c[2])};
        const glm::vec3 size = box.size();
        if (!std::isfinite(size.x + size.y + size.z + box.min.x + box.min.y + box.min.z)) {
            continue;
        }
        box.min -= tolerance;
        box.max += tolerance;
        prepared.index.push_back(t);
        prepared.vertices.push_back(mesh.triangles[t]);
        prepared.boxes.push_back(box);
        prepared.known.push_back(runOf[t]);
    }
    prepared.normals.resize(prepared.index.size());
    prepared.hasNormal.assign(prepared.index.size(), false);
    return prepared;
}

// A bounding-box hierarchy over the triangles in the shell's own order: a
// builder writes a part's triangles one after another, so each run of that
// order is a compact piece (any order is correct, only slower). Each node is a
// run, split in halves (at the edge of a known run near the middle, when there
// is one, so that a known run is whole in few nodes), so the hierarchy is
// built in one pass and each pair of triangles is met once.
struct Hierarchy {
    struct Node {
        Box box;
        std::int32_t known = -1;            // the known run all its triangles are in, or -1
        std::uint32_t first = 0, count = 0; // a run of the prepared triangles
        std::uint32_t left = 0, right = 0;  // children; none for a leaf (count <= kLeafSize)
        bool leaf() const { return count <= kLeafSize; }
    };
    std::vector<Node> nodes; // nodes[0] is the root

    // `edges`: where known runs begin and end among the prepared triangles, ascending.
    std::uint32_t build(const Prepared& p, const std::vector<std::uint32_t>& edges, std::uint32_t first,
                        std::uint32_t count)
    {
        const auto index = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back({p.boxes[first], p.known[first], first, count, 0, 0});
        if (count <= kLeafSize) {
            for (std::uint32_t k = first + 1; k < first + count; ++k) {
                nodes[index].box.include(p.boxes[k]);
                nodes[index].known = p.known[k] == nodes[index].known ? p.known[k] : -1;
            }
            return index;
        }
        std::uint32_t half = count / 2;
        const auto edge = std::lower_bound(edges.begin(), edges.end(), first + half);
        const auto inside = [&](auto e) { return e != edges.end() && *e > first && *e < first + count; };
        if (inside(edge) || (edge != edges.begin() && inside(edge - 1))) {
            const bool before =
                !inside(edge) || (inside(edge - 1) && first + half - *(edge - 1) < *edge - first - half);
            half = (before ? *(edge - 1) : *edge) - first;
        }
        const std::uint32_t left = build(p, edges, first, half);
        const std::uint32_t right = build(p, edges, first + half, count - half);
        Node& node = nodes[index];
        node.left = left;
        node.right = right;
        node.box = nodes[left].box;
        node.box.include(nodes[right].box);
        node.known = nodes[left].known == nodes[right].known ? nodes[left].known : -1;
        return index;
    }
};

} // namespace

std::optional<glm::vec3> trianglesCross(const Triangle& a, const Triangle& b, float tolerance)
{
    return crossWithNormals(a, planeNormal(a), b, planeNormal(b), tolerance);
}

std::optional<SelfCrossing> findSelfCrossing(const TriMesh& mesh, float tolerance,
                                             const std::vector<TriangleRun>& known)
{
    Prepared p = prepare(mesh, tolerance, known);
    const auto count = static_cast<std::uint32_t>(p.index.size());
    if (count < 2) {
        return std::nullopt;
    }
    Hierarchy hierarchy;
    hierarchy.nodes.reserve(2 * count / kLeafSize + 2);
    std::vector<std::uint32_t> edges;
    for (std::uint32_t i = 0; i < count; ++i) {
        if (i > 0 && p.known[i] != p.known[i - 1]) {
            edges.push_back(i);
        }
    }
    hierarchy.build(p, edges, 0, count);
    const std::vector<Hierarchy::Node>& nodes = hierarchy.nodes;
    const auto normal = [&](std::uint32_t i) -> const glm::vec3& {
        if (!p.hasNormal[i]) {
            p.normals[i] = planeNormal(corners(mesh, p.index[i]));
            p.hasNormal[i] = true;
        }
        return p.normals[i];
    };
    // Triangle i of leaf a against each j of leaf b (j after i when they are one leaf):
    // first the boxes and shared corners of all (no branch), then the few left.
    const auto testLeaves = [&](const Hierarchy::Node& a, const Hierarchy::Node& b,
                                bool same) -> std::optional<SelfCrossing> {
        for (std::uint32_t i = a.first; i < a.first + a.count; ++i) {
            std::uint32_t near[kLeafSize];
            std::uint32_t nearCount = 0;
            for (std::uint32_t j = same ? i + 1 : b.first; j < b.first + b.count; ++j) {
                near[nearCount] = j;
                nearCount += boxesMeet(p.boxes[i], p.boxes[j]) & !shareVertex(p.vertices[i], p.vertices[j]);
            }
            for (std::uint32_t k = 0; k < nearCount; ++k) {
                const std::uint32_t j = near[k];
                const glm::vec3 ni = normal(i), nj = normal(j);
                if (const auto point = crossWithNormals(corners(mesh, p.index[i]), ni,
                                                        corners(mesh, p.index[j]), nj, tolerance)) {
                    return SelfCrossing{std::min(p.index[i], p.index[j]), std::max(p.index[i], p.index[j]),
                                        *point};
                }
            }
        }
        return std::nullopt;
    };
    // Pairs of nodes whose triangles may cross: a node with itself, or two whose
    // boxes meet; never two within one known run.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pending;
    pending.reserve(128);
    pending.emplace_back(0, 0);
    while (!pending.empty()) {
        const auto [a, b] = pending.back();
        pending.pop_back();
        const Hierarchy::Node& na = nodes[a];
        const Hierarchy::Node& nb = nodes[b];
        if (na.known >= 0 && na.known == nb.known) {
            continue;
        }
        if (a == b) {
            if (na.leaf()) {
                if (auto found = testLeaves(na, na, true)) {
                    return found;
                }
            } else {
                pending.emplace_back(na.left, na.right);
                pending.emplace_back(na.right, na.right);
                pending.emplace_back(na.left, na.left);
            }
            continue;
        }
        if (!boxesMeet(na.box, nb.box)) {
            continue;
        }
        if (na.leaf() && nb.leaf()) {
            if (auto found = testLeaves(na, nb, false)) {
                return found;
            }
        } else if (nb.leaf() || (!na.leaf() && na.count >= nb.count)) {
            pending.emplace_back(na.right, b);
            pending.emplace_back(na.left, b);
        } else {
            pending.emplace_back(a, nb.right);
            pending.emplace_back(a, nb.left);
        }
    }
    return std::nullopt;
}

} // namespace platefit
