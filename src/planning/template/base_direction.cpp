// The direction a template's base faces (see base_direction.h). The largest
// smallest cosine over unit directions is the distance from the origin to the
// convex hull of the normals, and the direction is toward its nearest point
// (for a point x of the hull, min n.x/|x| <= that distance <= |x|). The
// nearest point is found by Frank-Wolfe steps with an exact line search: from
// x, toward the normal least along x. That normal is found as a pass over all
// of them would find it, but passing over the cones of normals (the patches
// of a cube map) that a bound on their angle to x shows cannot hold it.
#include "planning/template/base_direction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "mesh/unit_vector.h"

namespace platefit {

namespace {

// Steps until x is this close to the nearest point, in |x|^2 - x.n (about a
// hundredth of a degree on the cosine)...
constexpr double kGap = 1e-8;
// ...or at most this many (each a pass over the normals; when no direction
// has every normal facing it, the steps run to the origin and never stop).
constexpr int kMaxSteps = 4000;

// The normals of a patch of the unit sphere: [first, end) of the arrays,
// all within the angle whose cosine and sine these are of their centre.
struct NormalCone {
    std::size_t first = 0;
    std::size_t end = 0;
    glm::dvec3 centre{0.0};
    double cosRadius = 1.0;
    double sinRadius = 0.0;
};

// The cube's faces are split into this many patches each way: 96 cones.
constexpr int kConeSplit = 4;
// The cones' bounds are made smaller by this (relative to |d|), far above rounding.
constexpr double kBoundSlack = 1e-9;

// The cube-map patch of the unit sphere a unit normal lies in.
int coneOf(const glm::dvec3& n)
{
    const glm::dvec3 size = glm::abs(n);
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : (size.y >= size.z ? 1 : 2);
    const double u = n[(axis + 1) % 3] / size[axis], v = n[(axis + 2) % 3] / size[axis];
    auto cell = [](double t) { return std::clamp(int((t + 1.0) * 0.5 * kConeSplit), 0, kConeSplit - 1); };
    return ((2 * axis + (n[axis] > 0.0 ? 1 : 0)) * kConeSplit + cell(u)) * kConeSplit + cell(v);
}

// The unit normals of the triangles of some area, one array per coordinate,
// grouped into cones (so the search for the least along a direction passes
// over the cones that may hold it, the others bounded), each with its
// triangle's place among them, and their area-weighted mean.
struct Normals {
    std::vector<double> x, y, z;
    std::vector<std::uint32_t> place; // of each normal among those of the mesh's triangles of some area
    std::vector<NormalCone> cones;
    glm::dvec3 areaSum{0.0};
    double area = 0.0;

    std::size_t size() const { return x.size(); }
    glm::dvec3 operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }

    // The normal least along d (the first in place of equals), as a pass over
    // all of them would find it: a cone whose bound is above the least found
    // so far is passed over.
    std::size_t leastAlong(const glm::dvec3& d) const
    {
        const double length = glm::length(d);
        std::vector<double> bounds(cones.size(), -std::numeric_limits<double>::infinity());
        if (length > 0.0) {
            const glm::dvec3 unit = d / length;
            for (std::size_t k = 0; k < cones.size(); ++k) {
                const NormalCone& cone = cones[k];
                const double cosine = glm::dot(cone.centre, unit);
                // cos(angle to d + radius), when that sum is at most pi.
                const double least =
                    cosine >= -cone.cosRadius
                        ? cosine * cone.cosRadius - std::sqrt(std::max(0.0, 1.0 - cosine * cosine)) * cone.sinRadius
                        : -1.0;
                bounds[k] = length * (least - kBoundSlack);
            }
        }
        std::size_t least = 0;
        double lowest = std::numeric_limits<double>::infinity();
        auto pass = [&](const NormalCone& cone) {
            for (std::size_t i = cone.first; i < cone.end; ++i) {
                const double along = x[i] * d.x + y[i] * d.y + z[i] * d.z;
                if (along < lowest || (along == lowest && place[i] < place[least])) {
                    lowest = along;
                    least = i;
                }
            }
        };
        const std::size_t start = std::size_t(std::min_element(bounds.begin(), bounds.end()) - bounds.begin());
        pass(cones[start]);
        for (std::size_t k = 0; k < cones.size(); ++k) {
            if (k != start && bounds[k] <= lowest) {
                pass(cones[k]);
            }
        }
        return least;
    }
};

Normals unitNormals(const TriMesh& mesh)
{
    struct Unit {
        glm::dvec3 n;
        int cone;
        std::uint32_t place;
    };
    Normals normals;
    std::vector<Unit> units;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::dvec3 area(triangleAreaNormal(mesh, t));
        const double length = glm::length(area);
        if (length > 0.0) {
            const glm::dvec3 unit = area / length;
            units.push_back({unit, coneOf(unit), std::uint32_t(units.size())});
            normals.areaSum += area;
            normals.area += length;
        }
    }
    std::stable_sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.cone < b.cone; });
    for (std::size_t i = 0; i < units.size(); ++i) {
        normals.x.push_back(units[i].n.x);
        normals.y.push_back(units[i].n.y);
        normals.z.push_back(units[i].n.z);
        normals.place.push_back(units[i].place);
        if (i == 0 || units[i].cone != units[i - 1].cone) {
            normals.cones.push_back({i, i, glm::dvec3(0.0), 1.0, 0.0});
        }
        NormalCone& cone = normals.cones.back();
        cone.end = i + 1;
        cone.centre += units[i].n;
    }
    for (NormalCone& cone : normals.cones) {
        cone.centre = glm::normalize(cone.centre); // its normals lie within 55 degrees of a face's axis
        double least = 1.0;
        for (std::size_t i = cone.first; i < cone.end; ++i) {
            least = std::min(least, glm::dot(cone.centre, normals[i]));
        }
        cone.cosRadius = std::clamp(least - kBoundSlack, -1.0, 1.0);
        cone.sinRadius = std::sqrt(1.0 - cone.cosRadius * cone.cosRadius);
    }
    return normals;
}

} // namespace

float leastCosine(const TriMesh& mesh, const glm::vec3& up)
{
    float least = 1.0f;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 area = triangleAreaNormal(mesh, t);
        const float length = glm::length(area);
        if (length > 0.0f) {
            least = std::min(least, glm::dot(area, up) / length);
        }
    }
    return least;
}

BaseDirection heightFieldDirection(const TriMesh& mesh)
{
    const Normals normals = unitNormals(mesh);
    if (normals.size() == 0) {
        return {};
    }
    const glm::vec3 mean = unitOr(glm::vec3(normals.areaSum), glm::vec3(0.0f, 0.0f, 1.0f));
    glm::dvec3 x = normals.areaSum / normals.area; // in the hull: the normals' area-weighted mean
    for (int step = 0; step < kMaxSteps; ++step) {
        const glm::dvec3 n = normals[normals.leastAlong(x)];
        const glm::dvec3 toward = n - x;
        const double gap = -glm::dot(x, toward);
        if (gap <= kGap) {
            break;
        }
        x += std::clamp(gap / glm::dot(toward, toward), 0.0, 1.0) * toward;
    }
    // The origin inside the hull (no direction has every normal facing it):
    // the mean is as good a start for trimming as any.
    const glm::vec3 up = unitOr(glm::vec3(x), mean);
    const BaseDirection best{up, leastCosine(mesh, up)};
    const float meanCosine = leastCosine(mesh, mean);
    return meanCosine > best.leastCosine ? BaseDirection{mean, meanCosine} : best;
}

namespace {

double area(const TriMesh& mesh)
{
    double sum = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        sum += 0.5 * double(glm::length(triangleAreaNormal(mesh, t)));
    }
    return sum;
}

} // namespace

TrimmedTop standOnBase(SurfacePatch& top, const PatchPin& underRings)
{
    const float steepest = std::cos(glm::radians(kTopSteepestDeg));
    const BaseDirection whole = heightFieldDirection(top.mesh);
    if (whole.leastCosine >= steepest) {
        return {whole, 0.0};
    }
    const double before = area(top.mesh);
    const TriMesh rings = pinnedPart(top.mesh, underRings);
    const glm::vec3 up = heightFieldDirection(rings).up;
    keepFacing(top, up, steepest, underRings);
    keepLargestPiece(top);
    const bool ringsKept = pinnedPart(top.mesh, underRings).triangles.size() == rings.triangles.size();
    const BaseDirection left = heightFieldDirection(top.mesh);
    const float leastFromUp = leastCosine(top.mesh, up);
    return {left.leastCosine >= leastFromUp ? left : BaseDirection{up, leastFromUp}, before - area(top.mesh),
            ringsKept};
}

} // namespace platefit
