// Measuring a built plate against its bone: rays along the underside's normal
// from every underside vertex (the gap map), rays along each screw axis (the
// bone under each hole), and the rings' frames (each bridge's bend, twist and
// in-plane turn). The verdict is plate_verdict's.
#include "planning/fit/plate_fit.h"

#include <algorithm>
#include <cmath>

#include "mesh/unit_vector.h"
#include "planning/fit/detail/fracture_sides.h"
#include "planning/fit/detail/plate_spans.h"
#include "planning/fit/detail/plate_verdict.h"
#include "planning/plate/plate_centreline.h"

namespace platefit {

namespace {

// Gaps are looked for from this far above the underside: a plate that has
// sunk into the bone shows as a negative gap rather than none.
constexpr float kLookAbove = 1.0f;
// Bone facing the underside's look less than this (the cosine of 60 degrees)
// is a wall beside it, not bone under it.
constexpr float kFacingBone = 0.5f;
// Stations with no bone under them this close together are one stretch, mm.
constexpr float kSpanJoin = 0.5f;
// The shell's top and sides are looked at this far out for the bone's inside.
constexpr float kInsideReach = 5.0f;
// Measures named by their threshold (area_within_0_5mm, area_within_1_5mm).
constexpr float kCloseGap = 0.5f;
constexpr float kNearGap = 1.5f;

// Its ends included: there the bone ends, and a ray along its very edge may miss it.
bool overSpan(const std::vector<Span>& spans, float s)
{
    return std::any_of(spans.begin(), spans.end(),
                       [&](const Span& span) { return s >= span.fromS && s <= span.toS; });
}

// The ray that looks for the bone from kLookAbove before `point` on to `reach` after it.
Ray rayToBone(const glm::vec3& point, const glm::vec3& direction, float reach)
{
    return {point - kLookAbove * direction, direction, 0.0f, kLookAbove + reach};
}

// The distance from the looked-from point to the bone that a hit of rayToBone
// says (negative when the point is already inside), or none: bone met facing
// away (a gap's wall, bone seen edge-on) or from inside past the point (the
// inside of the bone, through a hole or a gap) is not bone under the point.
std::optional<float> gapOf(const SurfaceHit& hit, const glm::vec3& direction)
{
    const float facing = -glm::dot(hit.normal, direction);
    if (facing < 0.0f) {
        // Struck from inside before the point: it is deeper in the bone than we look from.
        return hit.distance <= kLookAbove ? std::optional<float>(-kLookAbove) : std::nullopt;
    }
    if (facing < kFacingBone) {
        return std::nullopt;
    }
    return hit.distance - kLookAbove;
}

// Along `direction` (unit) from `point`: how far to the bone under it (negative
// when the point is already inside, down to -kLookAbove) and the triangle met
// there, or none within `reach`.
std::optional<std::pair<float, std::uint32_t>> boneAlong(const Surface& surface, const glm::vec3& point,
                                                         const glm::vec3& direction, float reach)
{
    const auto hit = surface.pick(rayToBone(point, direction, reach));
    const std::optional<float> gap = hit ? gapOf(*hit, direction) : std::nullopt;
    return gap ? std::optional(std::pair{*gap, hit->triangle}) : std::nullopt;
}

// The spans an underside vertex is looked up in, and the centreline of its arm.
std::vector<Span>& spansOf(Fit& fit, const Implant& implant, const UndersideVertex& vertex)
{
    return implant.arms.empty() ? fit.spans : fit.armSpans[std::size_t(vertex.arm)];
}

const std::vector<CentrelinePoint>& centrelineOf(const Implant& implant, const UndersideVertex& vertex)
{
    return implant.arms.empty() ? implant.centreline
                                : implant.arms[std::size_t(vertex.arm)].baseline.centreline;
}

void measureGaps(const FitInputs& in, Fit& fit)
{
    const TriMesh& shell = in.implant.shell;
    std::vector<int> sampleOf(shell.positions.size(), -1);
    std::vector<float> stations;
    // The underside's vertices away from the path's spans look for the bone all at once.
    std::vector<Ray> rays;
    std::vector<std::size_t> rayOf;
    for (const UndersideVertex& vertex : in.implant.underside) {
        const float s = sOfSigma(centrelineOf(in.implant, vertex), vertex.sigma);
        stations.push_back(s);
        const bool spanned = overSpan(spansOf(fit, in.implant, vertex), s);
        sampleOf[vertex.vertex] = int(fit.gapMap.size());
        fit.gapMap.push_back({vertex.vertex, 0.0f, vertex.intendedGap, 0.0f, spanned});
        if (!spanned) {
            rays.push_back(rayToBone(shell.positions[vertex.vertex], vertex.normal, kGapReach));
            rayOf.push_back(fit.gapMap.size() - 1);
        }
    }
    std::vector<std::optional<SurfaceHit>> hits(rays.size());
    in.surface.pickMany(rays, hits);
    // Stations with no bone under them, per arm (one for a straight plate).
    std::vector<std::vector<float>> noBone(std::max<std::size_t>(1, in.implant.arms.size()));
    for (std::size_t r = 0; r < rays.size(); ++r) {
        GapSample& sample = fit.gapMap[rayOf[r]];
        const std::optional<float> gap = hits[r] ? gapOf(*hits[r], rays[r].direction) : std::nullopt;
        sample.gapMm = gap.value_or(0.0f) - (gap ? sample.intendedMm : 0.0f);
        sample.overSpan = !gap;
        if (!gap) {
            noBone[std::size_t(in.implant.underside[rayOf[r]].arm)].push_back(stations[rayOf[r]]);
        }
    }
    if (in.implant.arms.empty()) {
        fit.spans = withStations(std::move(fit.spans), std::move(noBone.front()), kSpanJoin);
    }
    for (std::size_t a = 0; a < fit.armSpans.size(); ++a) {
        fit.armSpans[a] = withStations(std::move(fit.armSpans[a]), std::move(noBone[a]), kSpanJoin);
    }
    // Each underside triangle's area shared among its corners.
    for (std::size_t t = 0; t < shell.triangles.size(); ++t) {
        const glm::uvec3& tri = shell.triangles[t];
        if (sampleOf[tri.x] < 0 || sampleOf[tri.y] < 0 || sampleOf[tri.z] < 0) {
            continue;
        }
        const float third = glm::length(triangleAreaNormal(shell, t)) / 6.0f;
        for (const std::uint32_t v : {tri.x, tri.y, tri.z}) {
            fit.gapMap[std::size_t(sampleOf[v])].areaMm2 += third;
        }
    }
    float area = 0.0f, weighted = 0.0f, close = 0.0f, near = 0.0f;
    for (const GapSample& sample : fit.gapMap) {
        if (sample.overSpan) {
            continue;
        }
        fit.maxGapMm = std::max(fit.maxGapMm, sample.gapMm);
        fit.maxPenetrationMm = std::max(fit.maxPenetrationMm, -(sample.gapMm + sample.intendedMm));
        area += sample.areaMm2;
        weighted += sample.areaMm2 * std::max(0.0f, sample.gapMm);
        close += sample.gapMm <= kCloseGap ? sample.areaMm2 : 0.0f;
        near += sample.gapMm <= kNearGap ? sample.areaMm2 : 0.0f;
    }
    if (area > 0.0f) {
        fit.meanGapMm = weighted / area;
        fit.areaWithin05 = close / area;
        fit.areaWithin15 = near / area;
    }
}

// The rest of the shell (its top and sides) is in the bone where a ray out along
// its normal leaves the bone (meets the bone's surface from inside) first.
float deepestElsewhere(const FitInputs& in, const std::vector<GapSample>& gapMap)
{
    const TriMesh& shell = in.implant.shell;
    std::vector<char> underside(shell.positions.size(), 0);
    for (const GapSample& sample : gapMap) {
        underside[sample.vertex] = 1;
    }
    float deepest = 0.0f;
    for (std::size_t v = 0; v < shell.positions.size(); ++v) {
        if (underside[v] || v >= shell.normals.size()) {
            continue;
        }
        const glm::vec3 out = shell.normals[v];
        const auto hit = in.surface.pick({shell.positions[v], out, 0.0f, kInsideReach});
        if (hit && glm::dot(hit->normal, out) > 0.0f) {
            deepest = std::max(deepest, hit->distance);
        }
    }
    return deepest;
}

RingFit measureHole(const FitInputs& in, const ImplantRing& ring)
{
    RingFit hole;
    const auto entry = boneAlong(in.surface, ring.centre, ring.screwAxis, kBoneThicknessCap);
    if (!entry) {
        return hole;
    }
    hole.boneBelow = true;
    hole.gapMm = std::max(0.0f, entry->first);
    hole.entryTriangle = entry->second;
    hole.intendedGapMm = ring.intendedGap;
    // From where the screw enters, on through the bone to where it leaves.
    const glm::vec3 start = ring.centre + hole.gapMm * ring.screwAxis;
    constexpr float step = 1e-3f; // past the entry's own triangle
    const auto exit = in.surface.pick({start, ring.screwAxis, step, kBoneThicknessCap});
    hole.boneThicknessMm = exit ? exit->distance : kBoneThicknessCap;
    hole.onBone = hole.gapMm <= in.thresholds.holeMaxGap;
    if (!hole.onBone) {
        return hole;
    }
    const float margin = in.thresholds.screwBoneMargin;
    for (const float length : in.plate.system.screwLengths) {
        if (length >= hole.gapMm + margin && length <= hole.gapMm + hole.boneThicknessMm - margin) {
            hole.screwMm = length;
        }
    }
    return hole;
}

float degreesBetween(const glm::vec3& a, const glm::vec3& b) { return glm::degrees(angleBetween(a, b)); }

BridgeFit measureBridge(const ImplantRing& a, const ImplantRing& b)
{
    const glm::vec3 normal = glm::normalize(a.normal + b.normal);
    const glm::vec3 along = glm::normalize(a.direction + b.direction);
    return {degreesBetween(a.normal, b.normal),
            degreesBetween(perpendicularTo(a.direction, normal), perpendicularTo(b.direction, normal)),
            degreesBetween(perpendicularTo(glm::cross(a.direction, a.normal), along),
                           perpendicularTo(glm::cross(b.direction, b.normal), along))};
}

} // namespace

const char* verdictName(Verdict verdict)
{
    switch (verdict) {
    case Verdict::Fits: return "fits";
    case Verdict::Check: return "check";
    case Verdict::DoesNotFit: return "does not fit";
    }
    return "check";
}

namespace {

// A shaped plate's bar measured by the frames at its ports: its rings'
// normals, and its own direction there for theirs.
BridgeFit measureBar(const Implant& implant, const ImplantBridge& bar)
{
    ImplantRing a = implant.vertex(bar.from), b = implant.vertex(bar.to);
    if (bar.frames.size() >= 2) {
        a.direction = bar.frames.front().t;
        b.direction = bar.frames.back().t;
    }
    return measureBridge(a, b);
}

// Where no bone is under the plate along a centreline, from `first`'s rim to
// `last`'s: the path's gaps and the crevices deeper than a screw's reach, a
// crack's whole mouth when it is narrower than two bend radii (as narrow as
// the plate cannot enter).
std::vector<Span> spansAlong(const FitInputs& in, const Baseline& baseline,
                             const std::vector<CentrelinePoint>& centreline, float first, float last)
{
    const float reach = 0.5f * in.plate.ringOuterDiameter;
    const float from = sOfSigma(centreline, std::min(first, last) - reach);
    const float to = sOfSigma(centreline, std::max(first, last) + reach);
    return spansUnder(baseline, centreline, from, to, in.thresholds.holeMaxGap,
                      2.0f * in.plate.system.minBendRadius);
}

} // namespace

Fit measureFit(const FitInputs& in)
{
    Fit fit;
    const Implant& implant = in.implant;
    if (implant.rings.empty() || implant.centreline.empty()) {
        return fit;
    }
    if (implant.arms.empty()) {
        fit.spans = spansAlong(in, in.baseline, implant.centreline, implant.rings.front().sigma,
                               implant.rings.back().sigma);
    }
    for (const ImplantArm& arm : implant.arms) {
        const float last = arm.vertices.size() > 1 ? implant.vertex(arm.vertices.back()).sigma : 0.0f;
        fit.armSpans.push_back(spansAlong(in, arm.baseline, arm.baseline.centreline, 0.0f, last));
    }
    measureGaps(in, fit);
    fit.maxPenetrationMm = std::max(fit.maxPenetrationMm, deepestElsewhere(in, fit.gapMap));
    for (const ImplantRing& ring : implant.rings) {
        fit.rings.push_back(measureHole(in, ring));
    }
    if (implant.arms.empty()) {
        for (std::size_t i = 0; i + 1 < implant.rings.size(); ++i) {
            BridgeFit bridge = measureBridge(implant.rings[i], implant.rings[i + 1]);
            if (i < implant.bridges.size()) {
                bridge.atLimit = implant.bridges[i].atLimit;
                bridge.boneTurnDeg = implant.bridges[i].boneTurnDeg;
            }
            fit.bridges.push_back(bridge);
        }
    }
    for (std::size_t i = 0; !implant.arms.empty() && i < implant.bridges.size(); ++i) {
        BridgeFit bar = measureBar(implant, implant.bridges[i]);
        bar.atLimit = implant.bridges[i].atLimit;
        bar.boneTurnDeg = implant.bridges[i].boneTurnDeg;
        fit.bridges.push_back(bar);
    }
    if (in.fracture && in.fracture->hasDirection()) {
        fit.fracture =
            holesAroundLine(*in.fracture, in.fractureIndex, implant, fit.rings, in.plate.holeDiameter);
    }
    if (!in.fragmentOf.empty()) {
        fit.fragments = screwsPerFragment(fit.rings, in.fragmentOf);
    }
    applyVerdict(fit, in.thresholds);
    return fit;
}

} // namespace platefit
