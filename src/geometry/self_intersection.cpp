// Triangles of one mesh that cross each other: a plane-and-interval test of two
// triangles with a tolerance, and a hierarchy of boxes over the shell's runs
// of triangles that hands it only the pairs whose boxes meet.
#include "geometry/self_intersection.h"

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

// A plane a node's triangles all lie in (within the tolerance), if they do:
// two coplanar triangles never cross, nor does a triangle that stays on one
// side of the other's plane, so a flat piece of the shell (a ring's faces)
// is tested against what reaches through its plane only.
struct NodePlane {
    glm::vec3 normal{0.0f}; // zero: the node's triangles are not in one plane
    float offset = 0.0f;    // dot(normal, p) of its points

    bool flat() const { return normal != glm::vec3(0.0f); }
    // Every point of the box within tolerance of one side of the plane.
    bool keepsToOneSide(const Box& box, float tolerance) const
    {
        const float centre = glm::dot(normal, box.center()) - offset;
        const float reach = glm::dot(glm::abs(normal), 0.5f * box.size());
        return centre - reach >= -tolerance || centre + reach <= tolerance;
    }
};

// A bounding-box hierarchy over the triangles in the shell's own order: a
// builder writes a part's triangles one after another, so each run of that
// order is a compact piece (any order is correct, only slower). Each node is a
// run, split in halves, so the hierarchy is built in one pass and each pair of
// triangles is met once.
struct Hierarchy {
    struct Node {
        Box box;
        NodePlane plane;
        std::uint32_t first = 0, count = 0; // a run of the kept triangles
        std::uint32_t left = 0, right = 0;  // children; none for a leaf (count <= kLeafSize)
        bool leaf() const { return count <= kLeafSize; }
    };
    std::vector<Node> nodes; // nodes[0] is the root
};

// The triangles that can be tested, in the shell's order: their mesh index,
// corners, box (grown by the tolerance) and plane.
struct Prepared {
    std::vector<std::uint32_t> index;
    std::vector<glm::uvec3> vertices;
    std::vector<Triangle> corners;
    std::vector<Box> boxes;
    std::vector<glm::vec3> normals;
};

// The plane of two nodes (or triangles) when it is one: the same normal, and
// the other's corners on it.
NodePlane commonPlane(const NodePlane& a, const NodePlane& b, const Box& bBox, float tolerance)
{
    if (!a.flat() || !b.flat() || glm::dot(a.normal, b.normal) < 1.0f - 1e-6f) {
        return {};
    }
    const float centre = glm::dot(a.normal, bBox.center()) - a.offset;
    const float reach = glm::dot(glm::abs(a.normal), 0.5f * bBox.size());
    return std::abs(centre) + reach <= 2.0f * tolerance ? a : NodePlane{};
}

std::uint32_t buildNode(Hierarchy& hierarchy, const Prepared& p, std::uint32_t first, std::uint32_t count,
                        float tolerance)
{
    const auto index = static_cast<std::uint32_t>(hierarchy.nodes.size());
    hierarchy.nodes.push_back({Box::none(), {}, first, count, 0, 0});
    Box box = p.boxes[first];
    NodePlane plane{p.normals[first], glm::dot(p.normals[first], p.corners[first][0])};
    if (count <= kLeafSize) {
        for (std::uint32_t k = first + 1; k < first + count; ++k) {
            box.include(p.boxes[k]);
            plane = commonPlane(plane, {p.normals[k], glm::dot(p.normals[k], p.corners[k][0])}, p.boxes[k],
                                tolerance);
        }
    } else {
        const std::uint32_t half = count / 2;
        const std::uint32_t left = buildNode(hierarchy, p, first, half, tolerance);
        const std::uint32_t right = buildNode(hierarchy, p, first + half, count - half, tolerance);
        const Hierarchy::Node& l = hierarchy.nodes[left];
        const Hierarchy::Node& r = hierarchy.nodes[right];
        box = l.box;
        box.include(r.box);
        plane = commonPlane(l.plane, r.plane, r.box, tolerance);
        hierarchy.nodes[index].left = left;
        hierarchy.nodes[index].right = right;
    }
    hierarchy.nodes[index].box = box;
    hierarchy.nodes[index].plane = plane;
    return index;
}

Prepared prepare(const TriMesh& mesh, float tolerance)
{
    Prepared prepared;
    const std::size_t count = mesh.triangles.size();
    prepared.index.reserve(count);
    prepared.vertices.reserve(count);
    prepared.corners.reserve(count);
    prepared.boxes.reserve(count);
    prepared.normals.reserve(count);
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
        prepared.corners.push_back(c);
        prepared.boxes.push_back(box);
        prepared.normals.push_back(planeNormal(c));
    }
    return prepared;
}

} // namespace

std::optional<glm::vec3> trianglesCross(const Triangle& a, const Triangle& b, float tolerance)
{
    return crossWithNormals(a, planeNormal(a), b, planeNormal(b), tolerance);
}

std::optional<SelfCrossing> findSelfCrossing(const TriMesh& mesh, float tolerance)
{
    const Prepared p = prepare(mesh, tolerance);
    const auto count = static_cast<std::uint32_t>(p.index.size());
    if (count < 2) {
        return std::nullopt;
    }
    Hierarchy hierarchy;
    hierarchy.nodes.reserve(2 * count / kLeafSize + 2);
    buildNode(hierarchy, p, 0, count, tolerance);
    const std::vector<Hierarchy::Node>& nodes = hierarchy.nodes;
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
                if (const auto point =
                        crossWithNormals(p.corners[i], p.normals[i], p.corners[j], p.normals[j], tolerance)) {
                    return SelfCrossing{std::min(p.index[i], p.index[j]), std::max(p.index[i], p.index[j]),
                                        *point};
                }
            }
        }
        return std::nullopt;
    };
    // Pairs of nodes whose triangles may cross: a node with itself (unless it
    // is flat), or two whose boxes meet and reach through each other's plane.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pending;
    pending.reserve(128);
    pending.emplace_back(0, 0);
    while (!pending.empty()) {
        const auto [a, b] = pending.back();
        pending.pop_back();
        const Hierarchy::Node& na = nodes[a];
        const Hierarchy::Node& nb = nodes[b];
        if (a == b) {
            if (na.plane.flat()) {
                continue;
            }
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
        if (!boxesMeet(na.box, nb.box) || (na.plane.flat() && na.plane.keepsToOneSide(nb.box, tolerance)) ||
            (nb.plane.flat() && nb.plane.keepsToOneSide(na.box, tolerance))) {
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
