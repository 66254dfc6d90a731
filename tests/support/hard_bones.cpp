// Hard bones (see hard_bones.h): the cracked sphere as a surface of revolution,
// the prisms and the holed slab by marching cubes of a field positive inside.
#include "support/hard_bones.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "mesh/mesh_io.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"
#include "volume/isosurface.h"

namespace platefit::test {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float radians(float degrees) { return degrees * kPi / 180.0f; }

// Points from a to b (a included, b not) at most `step` apart.
void appendSegment(std::vector<glm::vec2>& points, glm::vec2 a, glm::vec2 b, float step)
{
    const int n = std::max(1, int(std::ceil(glm::distance(a, b) / step)));
    for (int k = 0; k < n; ++k) {
        points.push_back(glm::mix(a, b, float(k) / float(n)));
    }
}

// The sphere's meridian from the north pole (included) to polar angle `to`
// (not included): rows `coarse` mm apart, but `fine` over the last `nearTo` mm,
// so they crowd toward the crack's edge.
void appendArc(std::vector<glm::vec2>& points, float radius, float to, float coarse, float fine, float nearTo)
{
    const float length = radius * to, near = std::min(nearTo, length), far = length - near;
    const int farRows = int(std::ceil(far / coarse)), nearRows = int(std::ceil(near / fine));
    const auto push = [&](float s) {
        points.push_back({radius * std::sin(s / radius), radius * std::cos(s / radius)});
    };
    for (int k = 0; k < farRows; ++k) {
        push(far * float(k) / float(farRows));
    }
    for (int k = 0; k < nearRows; ++k) {
        push(far + near * float(k) / float(nearRows));
    }
}

// Joins the rings of two consecutive profile points (counts na and nb, each
// starting at angle 0) by advancing along the ring whose next point comes first,
// so rings of different counts meet without a gap. A ring of one point is a
// pole: advancing on it makes no triangle. Outward when the profile runs from
// the north pole toward the south pole.
void zipRings(TriMesh& mesh, std::uint32_t a, std::uint32_t na, std::uint32_t b, std::uint32_t nb)
{
    std::uint32_t i = 0, j = 0;
    while (i < na || j < nb) {
        const bool advanceA = j == nb || (i < na && std::uint64_t(i + 1) * nb < std::uint64_t(j + 1) * na);
        if (advanceA) {
            if (na > 1) {
                mesh.triangles.push_back({a + i, b + j % nb, a + (i + 1) % na});
            }
            ++i;
        } else {
            if (nb > 1) {
                mesh.triangles.push_back({a + i % na, b + j, b + (j + 1) % nb});
            }
            ++j;
        }
    }
}

// Distance from p to the segment ab.
float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b)
{
    const glm::vec2 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::distance(p, a + t * ab);
}

// Signed distance to a simple polygon, positive inside (crossings of a ray
// toward +x decide inside).
float polygonField(const std::vector<glm::vec2>& polygon, glm::vec2 p)
{
    float nearest = std::numeric_limits<float>::max();
    bool inside = false;
    for (std::size_t k = 0, previous = polygon.size() - 1; k < polygon.size(); previous = k++) {
        const glm::vec2 a = polygon[previous], b = polygon[k];
        nearest = std::min(nearest, segmentDistance(p, a, b));
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
            inside = !inside;
        }
    }
    return inside ? nearest : -nearest;
}

// The surface where field (positive inside) is zero, sampled on a grid of
// `voxel` mm over [lo, hi] and beyond, so the solid keeps clear of the grid's
// border. The grid is offset by half a voxel from lo, so that faces at round
// coordinates fall between samples: marching cubes keeps its vertices 1% of a
// voxel off the samples, and a face through them would come out 1% off.
TriMesh fieldMesh(const std::function<float(glm::vec3)>& field, glm::vec3 lo, glm::vec3 hi, glm::vec3 voxel)
{
    const glm::vec3 origin = lo - 2.5f * voxel;
    const glm::ivec3 dims = glm::ivec3(glm::ceil((hi - lo) / voxel)) + 6;
    const Volume volume = sampleVolume(dims, voxel, origin, glm::mat3(1.0f), field);
    return extractIsosurface(volume, {0.0f}).mesh;
}

} // namespace

float CrackedSphere::edgeRho() const { return std::sqrt(radius * radius - 0.25f * width * width); }

float CrackedSphere::widthAt(float below) const
{
    return width + widening * std::clamp(below / (edgeRho() - floorRho()), 0.0f, 1.0f);
}

TriMesh crackedSphereMesh(const CrackedSphere& shape, float cell)
{
    const float fine = 0.25f * cell;
    const float edgeAngle = std::acos(0.5f * shape.width / shape.radius); // polar angle of the upper edge
    const glm::vec2 upperEdge{shape.edgeRho(), 0.5f * shape.width};
    const glm::vec2 upperFloor{shape.floorRho(), 0.5f * (shape.width + shape.widening)};
    // The northern half of the meridian, (rho, z), down to the floor's middle;
    // the southern half is its mirror image.
    std::vector<glm::vec2> profile;
    appendArc(profile, shape.radius, edgeAngle, cell, fine, 3.0f);
    appendSegment(profile, upperEdge, upperFloor, fine);
    appendSegment(profile, upperFloor, {upperFloor.x, 0.0f}, fine);
    const std::size_t north = profile.size();
    profile.push_back({upperFloor.x, 0.0f});
    for (std::size_t k = north; k-- > 0;) {
        profile.push_back({profile[k].x, -profile[k].y});
    }

    TriMesh mesh;
    std::vector<std::uint32_t> first, count;
    for (const glm::vec2 p : profile) {
        const std::uint32_t n =
            p.x < 1e-4f ? 1u : std::max(6u, std::uint32_t(std::ceil(2.0f * kPi * p.x / cell)));
        first.push_back(std::uint32_t(mesh.positions.size()));
        count.push_back(n);
        for (std::uint32_t k = 0; k < n; ++k) {
            const float t = 2.0f * kPi * float(k) / float(n);
            mesh.positions.push_back({p.x * std::cos(t), p.x * std::sin(t), p.y});
        }
    }
    for (std::size_t r = 0; r + 1 < profile.size(); ++r) {
        zipRings(mesh, first[r], count[r], first[r + 1], count[r + 1]);
    }
    computeVertexNormals(mesh);
    return mesh;
}

glm::vec3 ConcaveCorner::wallDirection() const
{
    return {-std::cos(radians(angleDeg)), 0.0f, std::sin(radians(angleDeg))};
}

glm::vec3 ConcaveCorner::wallNormal() const
{
    return {-std::sin(radians(angleDeg)), 0.0f, -std::cos(radians(angleDeg))};
}

Prism ConcaveCorner::prism() const
{
    const glm::vec2 up{wallDirection().x, wallDirection().z}, into{-wallNormal().x, -wallNormal().z};
    const glm::vec2 top = face * up, back = top + thickness * into;
    // The wall's back meets the floor's bottom z = -thickness.
    const float t = (-thickness - thickness * into.y) / up.y;
    const glm::vec2 heel = thickness * into + t * up;
    return {{{-face, -thickness}, heel, back, top, {0.0f, 0.0f}, {-face, 0.0f}}, halfLength};
}

float Ridge::footX() const { return height * std::tan(0.5f * radians(angleDeg)); }

Prism Ridge::prism() const
{
    return {{{-baseHalfWidth, -baseThickness},
             {baseHalfWidth, -baseThickness},
             {baseHalfWidth, 0.0f},
             {footX(), 0.0f},
             {0.0f, height},
             {-footX(), 0.0f},
             {-baseHalfWidth, 0.0f}},
            halfLength};
}

Prism ThinWall::prism() const
{
    const float h = 0.5f * thickness;
    return {{{-baseHalfWidth, -baseThickness},
             {baseHalfWidth, -baseThickness},
             {baseHalfWidth, 0.0f},
             {h, 0.0f},
             {h, height},
             {-h, height},
             {-h, 0.0f},
             {-baseHalfWidth, 0.0f}},
            halfLength};
}

TriMesh prismMesh(const Prism& prism, glm::vec3 voxel)
{
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec2 p : prism.profile) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const auto field = [&prism](glm::vec3 p) {
        return std::min(polygonField(prism.profile, {p.x, p.z}), prism.halfLength - std::abs(p.y));
    };
    return fieldMesh(field, {lo.x, -prism.halfLength, lo.y}, {hi.x, prism.halfLength, hi.y}, voxel);
}

TriMesh holedSlabMesh(const HoledSlab& slab, glm::vec3 voxel)
{
    const auto field = [&slab](glm::vec3 p) {
        float inside =
            std::min({slab.halfX - std::abs(p.x), slab.halfY - std::abs(p.y), -p.z, p.z + slab.thickness});
        for (const HoledSlab::Hole& hole : slab.holes) {
            inside = std::min(inside, glm::distance(glm::vec2(p.x, p.y), hole.centre) - 0.5f * hole.diameter);
        }
        return inside;
    };
    return fieldMesh(field, {-slab.halfX, -slab.halfY, -slab.thickness}, {slab.halfX, slab.halfY, 0.0f},
                     voxel);
}

const std::vector<HardBone>& hardBones()
{
    // Built once for every test of the binary: the meshes are immutable.
    static const std::vector<HardBone> bones = [] {
        std::vector<HardBone> all;
        for (const float width : {1.0f, 2.0f, 3.0f}) {
            CrackedSphere crack;
            crack.width = width;
            all.push_back({"crack_" + std::to_string(int(width)) + "mm", crackedSphereMesh(crack)});
        }
        for (const float angle : {80.0f, 110.0f}) {
            ConcaveCorner corner;
            corner.angleDeg = angle;
            all.push_back(
                {"corner_" + std::to_string(int(angle)), prismMesh(corner.prism(), {0.4f, 1.0f, 0.4f})});
        }
        all.push_back({"ridge_60", prismMesh(Ridge{}.prism(), {0.3f, 1.0f, 0.3f})});
        all.push_back({"thin_wall_1_5mm", prismMesh(ThinWall{}.prism(), {0.25f, 1.0f, 0.3f})});
        all.push_back({"holed_slab", holedSlabMesh(HoledSlab{})});
        return all;
    }();
    return bones;
}

std::filesystem::path writeHardBone(const HardBone& bone)
{
    const std::filesystem::path folder = outputDir() / "hard_bones";
    std::filesystem::create_directories(folder);
    const std::filesystem::path path = folder / (bone.name + ".stl");
    if (Status written = writeStl(path, bone.mesh); !written) {
        throw std::runtime_error("test could not write " + path.string() + ": " + written.error());
    }
    return path;
}

} // namespace platefit::test
