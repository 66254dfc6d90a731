// The outer pick: the ray's first hit, and rays parallel to it around it that
// tell a gap from a hollow of the bone. In a gap the outer surface lies on
// opposite sides of the ray, nearer than what the ray meets, and a step (a
// rim seen edge-on, where the bone ends) lies between. In a bowl or a concave
// corner the surface rises to its rim without a step, or on one side only: the
// ray's hit is bone.
#include "planning/bone/outer_pick.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/number_text.h"

namespace platefit {

namespace {

// Probes around the ray: this many directions, in opposite pairs, at radii
// this far apart (mm) out to the reach.
constexpr int kDirections = 8;
constexpr float kRadiusStep = 0.5f;
constexpr float kMaxReachMm = 50.0f; // the catalog's largest max_span_mm
// Between two probes whose depths differ by kMinGapDepthMm or more, the change
// is narrowed down this many times (to 1/16 of kRadiusStep, 0.03 mm): a depth
// still changing by kStepMm there is a step, not a slope (which would be 88
// deg or steeper).
constexpr int kRefinements = 4;
constexpr float kStepMm = 1.0f;
// A gap's wall seen at a slant rises toward its rim steeper than this (mm of
// depth per mm across); where the rise flattens, the outer surface begins.
constexpr float kWallSlope = 1.0f;
// Rims on opposite sides belong to one outer surface when their depths differ
// by no more than this per mm between them (a surface seen 70 deg from
// face-on), plus kLevelSlackMm.
constexpr float kLevelSlope = 3.0f;
constexpr float kLevelSlackMm = 0.5f;
// The outer surface's normal: the mean of the probes' facet normals up to
// this far beyond each rim (mm).
constexpr float kNormalBandMm = 2.0f;
// A typed point this close to the bone is on it (mm).
constexpr float kOnBoneMm = 1e-3f;
// The surface around a typed point: up to this much farther than its nearest
// bone (mm), so that a point deep in a gap sees the outer surface beside it
// too; its area vectors agree at least this well (|sum| / sum of |area|), or
// the bone there is too thin or folded to say which way is out.
constexpr float kAroundMm = 5.0f;
constexpr float kMinAgreement = 0.1f;
// A typed point faces the facet nearest it when it lies along its normal
// (within 8 deg: the foot is inside the facet, not on its edge), and that
// facet faces out when within 60 deg of the outward normal around.
const float kFacingCosine = std::cos(glm::radians(8.0f));
const float kOutwardCosine = 0.5f;

enum class Seen { Nothing, Front, Back };

struct Probe {
    Seen seen = Seen::Nothing;
    float depth = std::numeric_limits<float>::infinity(); // mm along the ray
    glm::vec3 facet{0.0f};                                // the hit triangle's normal
};

// Where the outer surface begins along one direction across the ray.
struct Rim {
    float radius = 0.0f;
    Probe at;
    bool step = false; // met across a step, not up a slope
};

glm::vec3 anyPerpendicular(const glm::vec3& unit)
{
    const glm::vec3 axis = std::abs(unit.x) < 0.6f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(unit, axis));
}

// Rays parallel to the one picked, offset across it.
class Prober {
public:
    Prober(const Surface& surface, const Ray& ray, float length)
        : m_surface(surface), m_ray(ray), m_length(length), m_unit(ray.direction / length)
    {
        const glm::vec3 e1 = anyPerpendicular(m_unit), e2 = glm::cross(m_unit, e1);
        for (int k = 0; k < kDirections; ++k) {
            const float angle = 2.0f * 3.14159265f * float(k) / float(kDirections);
            m_across[std::size_t(k)] = std::cos(angle) * e1 + std::sin(angle) * e2;
        }
    }

    const glm::vec3& unit() const { return m_unit; }

    Ray offset(int k, float radius) const
    {
        return {m_ray.origin + radius * m_across[std::size_t(k)], m_ray.direction, m_ray.tNear, m_ray.tFar};
    }

    Probe seen(const std::optional<SurfaceHit>& hit) const
    {
        if (!hit) {
            return {};
        }
        const glm::vec3 facet = m_surface.faceNormal(hit->triangle);
        return {glm::dot(facet, m_unit) < 0.0f ? Seen::Front : Seen::Back, hit->distance * m_length, facet};
    }

    Probe at(int k, float radius) const { return seen(m_surface.pick(offset(k, radius))); }

    // Every direction's probes at radii kRadiusStep, 2 kRadiusStep, ... up to
    // the reach: row k holds direction k's, with the ray's own first.
    std::vector<std::vector<Probe>> around(const Probe& centre, int radii) const
    {
        std::vector<Ray> rays;
        for (int k = 0; k < kDirections; ++k) {
            for (int j = 1; j <= radii; ++j) {
                rays.push_back(offset(k, float(j) * kRadiusStep));
            }
        }
        std::vector<std::optional<SurfaceHit>> hits(rays.size());
        m_surface.pickMany(rays, hits);
        std::vector<std::vector<Probe>> rows(kDirections, std::vector<Probe>{centre});
        for (std::size_t i = 0; i < hits.size(); ++i) {
            rows[i / std::size_t(radii)].push_back(seen(hits[i]));
        }
        return rows;
    }

private:
    const Surface& m_surface;
    Ray m_ray;
    float m_length;
    glm::vec3 m_unit;
    std::array<glm::vec3, kDirections> m_across{};
};

// Narrows the change between a deeper probe (or one that met nothing, or the
// inside) and a shallower one along direction k: the shallower side's probe
// nearest the change when it is a step; empty when it is a slope.
std::optional<Rim> stepBetween(const Prober& prober, int k, float deepRadius, Probe deep, float shallowRadius,
                               Probe shallow)
{
    for (int i = 0; i < kRefinements; ++i) {
        const float radius = 0.5f * (deepRadius + shallowRadius);
        const Probe middle = prober.at(k, radius);
        if (middle.seen != Seen::Front || middle.depth - shallow.depth > deep.depth - middle.depth) {
            deepRadius = radius;
            deep = middle;
        } else {
            shallowRadius = radius;
            shallow = middle;
        }
    }
    if (deep.seen != Seen::Front || deep.depth - shallow.depth > kStepMm) {
        return Rim{shallowRadius, shallow, true};
    }
    return std::nullopt;
}

// From a rim up the probes beyond it while each rises steeply from the one
// before: what a step meets may be a gap's wall seen at a slant (a step finds
// its foot), and its top, where the rise flattens, is the outer surface. The
// first probe past the rise lies on that surface itself. `next` is the first
// probe beyond the rim; it is left at the first one past the top.
Rim climb(Rim rim, const std::vector<Probe>& row, std::size_t& next)
{
    bool rose = false;
    for (; next < row.size() && row[next].seen == Seen::Front; ++next) {
        const float radius = float(next) * kRadiusStep;
        if (!(rim.at.depth - row[next].depth > kWallSlope * (radius - rim.radius))) {
            break;
        }
        rim = Rim{radius, row[next], rim.step};
        rose = true;
    }
    if (rose && next < row.size() && row[next].seen == Seen::Front && row[next].depth <= rim.at.depth) {
        rim = Rim{float(next) * kRadiusStep, row[next], rim.step};
        ++next;
    }
    return rim;
}

// Where the outer surface begins along direction k: the last probe that lies
// kMinGapDepthMm nearer than the ray's hit (or than the rim before it) across
// a step; or, when the ray's hit rises to one without a step (a wall seen at
// a slant, or a bowl), the top of that rise.
std::optional<Rim> rimAlong(const Prober& prober, int k, const std::vector<Probe>& row)
{
    std::optional<Rim> rim;
    std::size_t j = 1;
    while (j < row.size()) {
        const Probe& probe = row[j];
        const float limit = rim ? rim->at.depth : row[0].depth;
        if (probe.seen != Seen::Front || !(probe.depth < limit - kMinGapDepthMm)) {
            ++j;
            continue;
        }
        const Probe& before = row[j - 1];
        const float radius = float(j) * kRadiusStep;
        std::optional<Rim> found;
        if (before.seen != Seen::Front) {
            found = Rim{radius, probe, true};
        } else if (auto step = stepBetween(prober, k, radius - kRadiusStep, before, radius, probe)) {
            found = step;
        } else if (!rim) {
            found = Rim{radius, probe, false};
        } else {
            ++j; // the outer surface's own slope beyond its rim
            continue;
        }
        std::size_t next = found->radius < radius - 1e-4f ? j : j + 1;
        rim = climb(*found, row, next);
        j = next;
    }
    return rim;
}

// The sum of the facet normals of a rim and of the probes just beyond it that
// continue it (facets: a vertex normal at a rim leans toward the gap's wall).
glm::vec3 normalBeyond(const Rim& rim, const std::vector<Probe>& row)
{
    glm::vec3 sum = rim.at.facet;
    for (std::size_t j = 1; j < row.size(); ++j) {
        const float radius = float(j) * kRadiusStep;
        if (radius > rim.radius && radius <= rim.radius + kNormalBandMm && row[j].seen == Seen::Front &&
            std::abs(row[j].depth - rim.at.depth) < kMinGapDepthMm) {
            sum += row[j].facet;
        }
    }
    return sum;
}

std::string noOuterSurface(Seen seen)
{
    return seen == Seen::Nothing ? "no bone there"
                                 : "no outer surface of the bone there: only its inside shows (through a "
                                   "hole or a gap, with no outer surface close around it)";
}

// The unit area-weighted normal of the surface around p, when its facets agree on one.
std::optional<glm::vec3> outwardAround(const Surface& surface, const glm::vec3& p, float radius)
{
    std::vector<std::uint32_t> near;
    surface.trianglesNear(p, radius, near);
    glm::dvec3 sum(0.0);
    double total = 0.0;
    for (const std::uint32_t t : near) {
        const glm::dvec3 area(triangleAreaNormal(surface.mesh(), t));
        sum += area;
        total += glm::length(area);
    }
    const double length = glm::length(sum);
    if (!(total > 0.0) || length < kMinAgreement * total) {
        return std::nullopt;
    }
    return glm::vec3(sum / length);
}

} // namespace

Expected<OuterHit> pickOuterSurface(const Surface& surface, const Ray& ray, float gapReach)
{
    const float length = glm::length(ray.direction);
    const bool finite = std::isfinite(ray.origin.x) && std::isfinite(ray.origin.y) &&
                        std::isfinite(ray.origin.z) && std::isfinite(length);
    if (!finite || !(length > 0.0f)) {
        return fail(noOuterSurface(Seen::Nothing));
    }
    const Prober prober(surface, ray, length);
    const std::optional<SurfaceHit> first = surface.pick(ray);
    const Probe centre = prober.seen(first);

    const float reach =
        std::isfinite(gapReach) ? std::clamp(gapReach, kRadiusStep, kMaxReachMm) : kDefaultGapReachMm;
    const int radii = int(std::ceil(reach / kRadiusStep - 1e-4f));
    const std::vector<std::vector<Probe>> rows = prober.around(centre, radii);
    std::array<std::optional<Rim>, kDirections> rims;
    for (int k = 0; k < kDirections; ++k) {
        rims[std::size_t(k)] = rimAlong(prober, k, rows[std::size_t(k)]);
    }
    // The outer surface's depth on the ray: between each pair of opposite rims
    // of one surface, as a plane through them would have it.
    float levels = 0.0f;
    int pairs = 0;
    glm::vec3 normal(0.0f);
    for (int k = 0; k < kDirections / 2; ++k) {
        const std::optional<Rim>& a = rims[std::size_t(k)];
        const std::optional<Rim>& b = rims[std::size_t(k + kDirections / 2)];
        if (!a || !b || (!a->step && !b->step)) {
            continue;
        }
        const float apart = a->radius + b->radius;
        if (std::abs(a->at.depth - b->at.depth) > kLevelSlope * apart + kLevelSlackMm) {
            continue;
        }
        levels += (b->radius * a->at.depth + a->radius * b->at.depth) / apart;
        normal +=
            normalBeyond(*a, rows[std::size_t(k)]) + normalBeyond(*b, rows[std::size_t(k + kDirections / 2)]);
        ++pairs;
    }
    if (pairs == 0) {
        if (centre.seen != Seen::Front) {
            return fail(noOuterSurface(centre.seen));
        }
        return OuterHit{first->point, first->normal, false, first->triangle, first->distance};
    }
    const float depth = levels / float(pairs);
    const float normalLength = glm::length(normal);
    OuterHit gap;
    gap.point = ray.origin + depth * prober.unit();
    gap.normal = normalLength > 1e-6f ? normal / normalLength : -prober.unit();
    gap.inGap = true;
    gap.distance = depth / length;
    return gap;
}

Expected<OuterHit> snapToOuterSurface(const Surface& surface, const glm::vec3& point, const std::string& what,
                                      float gapReach)
{
    const auto nearest = snapToSurface(surface, point, what);
    if (!nearest) {
        return Error{nearest.error()};
    }
    const OuterHit onBone{nearest->point, nearest->normal, false, nearest->triangle, nearest->distance};
    if (nearest->distance <= kOnBoneMm) {
        return onBone;
    }
    const std::optional<glm::vec3> outward = outwardAround(surface, point, nearest->distance + kAroundMm);
    if (!outward) {
        return onBone;
    }
    // Straight above or below a facet that faces out, the point is near that bone (a
    // groove's floor, the front beside a gap); beside a gap's wall or off its rim it is not.
    const glm::vec3 facet = surface.faceNormal(nearest->triangle);
    const glm::vec3 offset = (point - nearest->point) / nearest->distance;
    if (std::abs(glm::dot(offset, facet)) > kFacingCosine && glm::dot(facet, *outward) > kOutwardCosine) {
        return onBone;
    }
    // From above the point, as far as a point is let be off the bone; the gap's
    // level no farther from the point than its walls or rim and a gap's depth.
    const float reach = snapReach(surface);
    const Ray down{point + (reach + kAroundMm) * *outward, -*outward};
    const auto outer = pickOuterSurface(surface, down, gapReach);
    if (!outer || !outer->inGap ||
        glm::distance(outer->point, point) > std::min(reach, nearest->distance + kMinGapDepthMm)) {
        return onBone;
    }
    OuterHit inGap = *outer;
    inGap.distance = glm::distance(inGap.point, point);
    return inGap;
}

float snapReach(const Surface& surface) { return std::max(5.0f, 0.05f * surface.bounds().diagonal()); }

Expected<SurfaceHit> snapToSurface(const Surface& surface, const glm::vec3& point, const std::string& what)
{
    const float reach = snapReach(surface);
    const auto hit = surface.closestPoint(point, reach);
    if (!hit) {
        return fail("no surface within " + fixedText(reach, 1) + " mm of " + what + " (" +
                    fixedText(point.x, 1) + ", " + fixedText(point.y, 1) + ", " +
                    fixedText(point.z, 1) + ")");
    }
    return *hit;
}

} // namespace platefit
