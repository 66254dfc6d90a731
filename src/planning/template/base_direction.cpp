// The direction a template's base faces (see base_direction.h). The largest
// smallest cosine over unit directions is the distance from the origin to the
// convex hull of the normals, and the direction is toward its nearest point
// (for a point x of the hull, min n.x/|x| <= that distance <= |x|). The
// nearest point is found by Frank-Wolfe steps with an exact line search: from
// x, toward the normal least along x.
#include "planning/template/base_direction.h"

#include <algorithm>
#include <cmath>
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

// The unit normals of the triangles of some area, one array per coordinate
// (so the search for the least along a direction runs over plain arrays),
// and their area-weighted mean.
struct Normals {
    std::vector<double> x, y, z;
    glm::dvec3 areaSum{0.0};
    double area = 0.0;

    std::size_t size() const { return x.size(); }
    glm::dvec3 operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }

    // The first of the normals least along d.
    std::size_t leastAlong(const glm::dvec3& d) const
    {
        std::size_t least = 0;
        double lowest = x[0] * d.x + y[0] * d.y + z[0] * d.z;
        for (std::size_t i = 1; i < x.size(); ++i) {
            const double along = x[i] * d.x + y[i] * d.y + z[i] * d.z;
            if (along < lowest) {
                lowest = along;
                least = i;
            }
        }
        return least;
    }
};

Normals unitNormals(const TriMesh& mesh)
{
    Normals normals;
    for (auto* coordinate : {&normals.x, &normals.y, &normals.z}) {
        coordinate->reserve(mesh.triangles.size());
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::dvec3 area(triangleAreaNormal(mesh, t));
        const double length = glm::length(area);
        if (length > 0.0) {
            const glm::dvec3 unit = area / length;
            normals.x.push_back(unit.x);
            normals.y.push_back(unit.y);
            normals.z.push_back(unit.z);
            normals.areaSum += area;
            normals.area += length;
        }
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
