// Bones made hard on purpose for the plate builder (issue 20): a sphere with an
// overhanging crack, concave corners, a sharp ridge, a thin wall and a slab with
// holes. Each is a closed, outward-oriented, welded mesh in mm with vertex
// normals, and each is described here by its analytic shape, so a test can
// compute what a plate on it should do. The prisms and the slab are sampled as
// a field on a grid and turned into a surface by the project's own marching
// cubes (their convex edges and concave corners are rounded within one voxel);
// the sphere is a surface of revolution, exact up to its facets.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"

namespace platefit::test {

// A ball of `radius` about the origin with a crack all around its equator (the
// great circle z = 0). Seen in a half-plane through the z axis (rho, the
// distance from the axis, and z), the crack's edges are the circle's points at
// z = +-width / 2; its walls run straight from there down to its floor, the
// cylinder rho = radius - depth, which they meet at z = +-(width + widening) / 2.
// So the crack is `width` wide at the surface and widens toward its floor: its
// walls overhang.
struct CrackedSphere {
    float radius = 50.0f;
    float width = 2.0f;    // between the edges, mm
    float depth = 5.0f;    // from the sphere to the floor
    float widening = 1.0f; // how much wider the floor is than the mouth

    // Distance from the z axis of the crack's edges.
    float edgeRho() const;
    float floorRho() const { return radius - depth; }
    // The crack's width (along z) at `below` mm below its edges, toward the axis
    // (0: the mouth, edgeRho() - floorRho(): the floor).
    float widthAt(float below) const;
};

// Rings of about `cell` mm around the z axis and along the sphere, finer (a
// quarter of it) on the crack's walls and floor and near its edges. Closed.
TriMesh crackedSphereMesh(const CrackedSphere& shape, float cell = 1.0f);

// A prism along y (|y| <= halfLength) over a simple polygon in the xz plane,
// given counter-clockwise (x right, z up).
struct Prism {
    std::vector<glm::vec2> profile; // (x, z)
    float halfLength = 30.0f;
};

// An L-shaped solid with a concave corner of `angleDeg` between its floor and
// its wall, along the y axis: the floor's top is z = 0 for x in [-face, 0], the
// wall's face runs from the corner along wallDirection() for `face` mm. Both are
// `thickness` thick (the floor below z = 0, the wall behind its face).
struct ConcaveCorner {
    float angleDeg = 80.0f;
    float face = 50.0f;
    float thickness = 10.0f;
    float halfLength = 30.0f;

    // Up the wall's face from the corner, in the xz plane: (-cos a, 0, sin a).
    glm::vec3 wallDirection() const;
    // The face's outward normal (toward the floor's side): (-sin a, 0, -cos a).
    glm::vec3 wallNormal() const;
    Prism prism() const;
};

// A convex wedge on a slab: the crest is the line x = 0, z = height; its flanks
// meet there at `angleDeg` and come down to the slab's top z = 0 at
// x = +-height * tan(angleDeg / 2); the slab is x in [-baseHalfWidth,
// baseHalfWidth], z in [-baseThickness, 0].
struct Ridge {
    float angleDeg = 60.0f;
    float height = 25.0f;
    float baseHalfWidth = 40.0f;
    float baseThickness = 10.0f;
    float halfLength = 30.0f;

    float footX() const; // where a flank meets the slab's top
    Prism prism() const;
};

// A fin `thickness` thick (|x| <= thickness / 2) and `height` tall (z in [0,
// height]) standing on a slab x in [-baseHalfWidth, baseHalfWidth], z in
// [-baseThickness, 0].
struct ThinWall {
    float thickness = 1.5f;
    float height = 15.0f;
    float baseHalfWidth = 30.0f;
    float baseThickness = 8.0f;
    float halfLength = 25.0f;

    Prism prism() const;
};

// A slab x in [-halfX, halfX], y in [-halfY, halfY], z in [-thickness, 0] with
// round holes straight through it (along z).
struct HoledSlab {
    struct Hole {
        glm::vec2 centre; // (x, y)
        float diameter;
    };
    float halfX = 35.0f;
    float halfY = 20.0f;
    float thickness = 6.0f;
    std::vector<Hole> holes{{{-17.0f, 0.0f}, 3.0f}, {{0.0f, 0.0f}, 5.0f}, {{17.0f, 0.0f}, 8.0f}};
};

// Marching cubes of the prism's field with voxels of `voxel` mm (x, y, z): the
// shape does not change along y, so y may be coarser.
TriMesh prismMesh(const Prism& prism, glm::vec3 voxel);
TriMesh holedSlabMesh(const HoledSlab& slab, glm::vec3 voxel = {0.3f, 0.3f, 0.5f});

struct HardBone {
    std::string name; // a file name without extension: "crack_2mm", "corner_80"
    TriMesh mesh;
};

// Every hard bone of the property test, built once: cracks of 1, 2 and 3 mm,
// corners of 80 and 110 deg, a 60 deg ridge, a 1.5 mm wall and the holed slab,
// each with the default parameters above.
const std::vector<HardBone>& hardBones();

// Writes the bone as binary STL to outputDir()/hard_bones/<name>.stl, so that
// `platefit place --mesh` opens what a test planned on; returns the path.
std::filesystem::path writeHardBone(const HardBone& bone);

} // namespace platefit::test
