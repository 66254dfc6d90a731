// Synthetic surfaces for the tests: grids and an icosphere, welded by building
// shared edges from the same lattice coordinates (so they are bit-identical).
#include "support/synthetic_surfaces.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace platefit::test {

namespace {

constexpr float kPi = 3.14159265358979f;

int cellCount(float extent, float cellSize) { return std::max(1, int(std::lround(extent / cellSize))); }

// Coordinate i of n steps from lo to hi; every face that shares a line uses the
// same call, so the shared vertices weld.
float lattice(float lo, float hi, int n, int i) { return i == n ? hi : lo + (hi - lo) * float(i) / float(n); }

// Appends an nu x nv grid whose corner (i, j) is at(i, j). Triangles face along
// (at(i+1, j) - at(i, j)) x (at(i, j+1) - at(i, j)), or the opposite when flip.
template <class At, class Keep> void appendGrid(TriMesh& mesh, int nu, int nv, bool flip, At at, Keep keep)
{
    const auto base = std::uint32_t(mesh.positions.size());
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            mesh.positions.push_back(at(i, j));
        }
    }
    const auto index = [&](int i, int j) { return base + std::uint32_t(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            if (!keep(i, j)) {
                continue;
            }
            const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                                d = index(i, j + 1);
            if (flip) {
                mesh.triangles.push_back({a, c, b});
                mesh.triangles.push_back({a, d, c});
            } else {
                mesh.triangles.push_back({a, b, c});
                mesh.triangles.push_back({a, c, d});
            }
        }
    }
}

template <class At> void appendGrid(TriMesh& mesh, int nu, int nv, bool flip, At at)
{
    appendGrid(mesh, nu, nv, flip, at, [](int, int) { return true; });
}

TriMesh finish(TriMesh mesh)
{
    weldIdenticalPositions(mesh);
    computeVertexNormals(mesh);
    return mesh;
}

// For shapes that are convex about the origin: turn every triangle to face away from it.
void orientAwayFromOrigin(TriMesh& mesh)
{
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        auto& tri = mesh.triangles[t];
        const glm::vec3 centroid =
            (mesh.positions[tri.x] + mesh.positions[tri.y] + mesh.positions[tri.z]) / 3.0f;
        if (glm::dot(triangleAreaNormal(mesh, t), centroid) < 0.0f) {
            std::swap(tri.y, tri.z);
        }
    }
}

// Heightfield grid over |x|, |y| <= size / 2.
template <class Height, class Keep> TriMesh heightField(float size, float cellSize, Height height, Keep keep)
{
    TriMesh mesh;
    const int n = cellCount(size, cellSize);
    const float h = 0.5f * size;
    appendGrid(
        mesh, n, n, false,
        [&](int i, int j) {
            const float x = lattice(-h, h, n, i), y = lattice(-h, h, n, j);
            return glm::vec3(x, y, height(x, y));
        },
        keep);
    return finish(std::move(mesh));
}

} // namespace

TriMesh planeMesh(float size, float cellSize)
{
    return heightField(
        size, cellSize, [](float, float) { return 0.0f; }, [](int, int) { return true; });
}

TriMesh planeWithHoleMesh(float size, float holeHalfWidth, float cellSize)
{
    const int n = cellCount(size, cellSize);
    const float cell = size / float(n);
    const auto keep = [&](int i, int j) {
        const float cx = -0.5f * size + (float(i) + 0.5f) * cell;
        const float cy = -0.5f * size + (float(j) + 0.5f) * cell;
        return std::abs(cx) > holeHalfWidth || std::abs(cy) > holeHalfWidth;
    };
    return heightField(
        size, cellSize, [](float, float) { return 0.0f; }, keep);
}

TriMesh slotPlaneMesh(float size, float slotHalfWidth, float cellSize)
{
    const int n = cellCount(size, cellSize);
    const float cell = size / float(n);
    const auto keep = [&](int i, int) {
        return std::abs(-0.5f * size + (float(i) + 0.5f) * cell) > slotHalfWidth;
    };
    return heightField(
        size, cellSize, [](float, float) { return 0.0f; }, keep);
}

TriMesh sineWaveMesh(float amplitude, float wavelength, float size, float cellSize)
{
    return heightField(
        size, cellSize, [&](float x, float) { return amplitude * std::sin(2.0f * kPi * x / wavelength); },
        [](int, int) { return true; });
}

TriMesh sphereMesh(float radius, int subdivisions)
{
    TriMesh mesh;
    const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
    const glm::vec3 corners[12] = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (const auto& c : corners) {
        mesh.positions.push_back(glm::normalize(c));
    }
    mesh.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(mesh.positions.size()));
            if (inserted) {
                mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            }
            return it->second;
        };
        std::vector<glm::uvec3> finer;
        finer.reserve(mesh.triangles.size() * 4);
        for (const auto& t : mesh.triangles) {
            const std::uint32_t ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
            finer.push_back({t.x, ab, ca});
            finer.push_back({t.y, bc, ab});
            finer.push_back({t.z, ca, bc});
            finer.push_back({ab, bc, ca});
        }
        mesh.triangles = std::move(finer);
    }
    for (auto& p : mesh.positions) {
        p *= radius;
    }
    orientAwayFromOrigin(mesh);
    computeVertexNormals(mesh);
    return mesh;
}

TriMesh cylinderMesh(glm::vec3 axis, float radius, float length, int segments)
{
    const glm::vec3 a = glm::normalize(axis);
    const glm::vec3 helper = std::abs(a.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::vec3 u = glm::normalize(glm::cross(helper, a));
    const glm::vec3 v = glm::cross(a, u);
    const int rows = cellCount(length, 1.0f);
    const auto rim = [&](int k, float t) {
        const float angle = 2.0f * kPi * float(k % segments) / float(segments);
        return t * a + radius * (std::cos(angle) * u + std::sin(angle) * v);
    };
    TriMesh mesh;
    appendGrid(mesh, segments, rows, false,
               [&](int i, int j) { return rim(i, lattice(-0.5f * length, 0.5f * length, rows, j)); });
    for (const float t : {-0.5f * length, 0.5f * length}) {
        const auto centre = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(t * a);
        for (int k = 0; k < segments; ++k) {
            const auto first = std::uint32_t(mesh.positions.size());
            mesh.positions.push_back(rim(k, t));
            mesh.positions.push_back(rim(k + 1, t));
            mesh.triangles.push_back({centre, first, first + 1});
        }
    }
    orientAwayFromOrigin(mesh);
    return finish(std::move(mesh));
}

TriMesh gridBoxMesh(glm::vec3 lo, glm::vec3 hi, float cellSize)
{
    const glm::vec3 extent = hi - lo;
    const int nx = cellCount(extent.x, cellSize), ny = cellCount(extent.y, cellSize),
              nz = cellCount(extent.z, cellSize);
    const auto X = [&](int i) { return lattice(lo.x, hi.x, nx, i); };
    const auto Y = [&](int i) { return lattice(lo.y, hi.y, ny, i); };
    const auto Z = [&](int i) { return lattice(lo.z, hi.z, nz, i); };
    TriMesh mesh;
    appendGrid(mesh, nx, ny, true, [&](int i, int j) { return glm::vec3(X(i), Y(j), lo.z); });
    appendGrid(mesh, nx, ny, false, [&](int i, int j) { return glm::vec3(X(i), Y(j), hi.z); });
    appendGrid(mesh, nx, nz, false, [&](int i, int j) { return glm::vec3(X(i), lo.y, Z(j)); });
    appendGrid(mesh, nx, nz, true, [&](int i, int j) { return glm::vec3(X(i), hi.y, Z(j)); });
    appendGrid(mesh, ny, nz, true, [&](int i, int j) { return glm::vec3(lo.x, Y(i), Z(j)); });
    appendGrid(mesh, ny, nz, false, [&](int i, int j) { return glm::vec3(hi.x, Y(i), Z(j)); });
    return finish(std::move(mesh));
}

TriMesh boxEdgeMesh(float cellSize)
{
    return gridBoxMesh({-60.0f, -30.0f, -40.0f}, {0.0f, 30.0f, 0.0f}, cellSize);
}

TriMesh concaveCornerMesh(float cellSize)
{
    const int nx = cellCount(60.0f, cellSize), ny = cellCount(60.0f, cellSize);
    const auto X = [&](int i) { return lattice(-60.0f, 0.0f, nx, i); };
    const auto Y = [&](int i) { return lattice(-30.0f, 30.0f, ny, i); };
    const auto Z = [&](int i) { return lattice(0.0f, 60.0f, nx, i); };
    TriMesh mesh;
    appendGrid(mesh, nx, ny, false, [&](int i, int j) { return glm::vec3(X(i), Y(j), 0.0f); });
    appendGrid(mesh, ny, nx, true, [&](int i, int j) { return glm::vec3(0.0f, Y(i), Z(j)); });
    return finish(std::move(mesh));
}

TriMesh grooveMesh(float width, float depth, float size, float cellSize)
{
    const float h = 0.5f * size, w = 0.5f * width;
    const int ny = cellCount(size, cellSize), nPlane = cellCount(h - w, cellSize),
              nWall = cellCount(depth, cellSize), nFloor = cellCount(width, cellSize);
    const auto Y = [&](int j) { return lattice(-h, h, ny, j); };
    TriMesh mesh;
    appendGrid(mesh, nPlane, ny, false,
               [&](int i, int j) { return glm::vec3(lattice(-h, -w, nPlane, i), Y(j), 0.0f); });
    appendGrid(mesh, nWall, ny, false,
               [&](int i, int j) { return glm::vec3(-w, Y(j), lattice(0.0f, -depth, nWall, i)); });
    appendGrid(mesh, nFloor, ny, false,
               [&](int i, int j) { return glm::vec3(lattice(-w, w, nFloor, i), Y(j), -depth); });
    appendGrid(mesh, nWall, ny, false,
               [&](int i, int j) { return glm::vec3(w, Y(j), lattice(-depth, 0.0f, nWall, i)); });
    appendGrid(mesh, nPlane, ny, false,
               [&](int i, int j) { return glm::vec3(lattice(w, h, nPlane, i), Y(j), 0.0f); });
    return finish(std::move(mesh));
}

TriMesh bowlMesh(float radius, float size, float cellSize)
{
    return heightField(
        size, cellSize,
        [&](float x, float y) { return radius - std::sqrt(std::max(0.0f, radius * radius - x * x - y * y)); },
        [](int, int) { return true; });
}

TriMesh gappedSlabMesh(float halfGap, float thickness, float farWall, float size, float cellSize)
{
    const float h = 0.5f * size;
    TriMesh mesh = gridBoxMesh({-h, -h, -thickness}, {-halfGap, h, 0.0f}, cellSize);
    appendMesh(mesh, gridBoxMesh({halfGap, -h, -thickness}, {h, h, 0.0f}, cellSize));
    TriMesh wall = planeMesh(size, 2.0f * cellSize);
    for (glm::vec3& p : wall.positions) {
        p.z = -farWall;
    }
    appendMesh(mesh, wall);
    return mesh;
}

} // namespace platefit::test
