// A plate across a real-looking fracture: a gap of 2-4 mm whose middle
// zigzags under the plate (support/zigzag_gap.h), cut through the sample CT's
// forehead and chin and into skull_yahoo's forehead. An M-4320 centred on it,
// its long middle bar over the gap, has every hole on bone; on a forehead it
// bends little and fits. The underside over the missing bone is a span, not a
// gap, across the bar's whole width (the band is asked, not the code), and the
// largest gap is the bone beside the gap, under 1.5 mm. Across the chin's
// midline the bone turns 28 degrees under the middle bar: the plate is
// "check" for that bend alone, never for a gap.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "mesh/mesh_io.h"
#include "planning/baseline_checks.h"
#include "planning/bone/bone.h"
#include "planning/plate_checks.h"
#include "support/test_files.h"
#include "support/zigzag_gap.h"

using namespace platefit;

namespace {

constexpr float kRefineRadius = 20.0f; // the cut's neighbourhood refined...
constexpr float kFinestEdge = 0.5f;    // ...to triangles this small, so the gap's edges follow the band

// Whether the spans' union covers [from, to] of the path's arc length.
bool covered(std::vector<Span> spans, float from, float to)
{
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.fromS < b.fromS; });
    float reached = from;
    for (const Span& span : spans) {
        if (span.fromS <= reached) {
            reached = std::max(reached, span.toS);
        }
    }
    return reached >= to;
}

// An M-4320 centred on the band's middle along its `along`, on the bone with
// the band cut out: its holes on bone, the missing bone spanned, no gap over
// 1.5 mm. Its fit, for the verdict.
Fit checkSpannedAcross(const TriMesh& bone, const test::ZigzagBand& band)
{
    const auto cut = test::surfaceOf(test::withoutZigzag(bone, band, kRefineRadius, kFinestEdge));
    const PlannedPlate planned{"M-4320", band.centre, band.along, {}, BaselineMethod::Walk, 1.0f, true};
    const PlateGeometry geometry =
        computePlate(*cut, test::builtinCatalog(), planned, PlateRequest{true, false});
    REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
    REQUIRE(geometry.implant);
    REQUIRE(geometry.fit);
    const Fit& fit = *geometry.fit;
    const PlateSpec& plate = *test::builtinCatalog().find("M-4320");
    const FitThresholds& limits = test::builtinCatalog().fit();

    // Every hole on bone beside the gap, and small bends.
    for (std::size_t i = 0; i < fit.rings.size(); ++i) {
        CAPTURE(i);
        CHECK(fit.rings[i].onBone);
        CHECK(fit.rings[i].gapMm < 0.5f);
        CHECK_FALSE(band.contains(geometry.implant->rings[i].centre, -0.5f * plate.ringOuterDiameter));
    }

    // Every underside vertex over the band is over a span; there is such a vertex.
    int overBand = 0;
    for (const GapSample& sample : fit.gapMap) {
        const glm::vec3 p = geometry.implant->shell.positions[sample.vertex];
        if (band.contains(p)) {
            ++overBand;
            CAPTURE(p);
            CHECK(sample.overSpan);
        }
    }
    CHECK(overBand > 20);
    // The spans cover the band along the path wherever it runs under the middle bar's width
    // (a station is the path's arc length from the centre: the band's u, the chin curving little
    // over the gap's 4 mm; the underside's vertices a bar's mesh apart, hence the 0.3 mm).
    const auto [lo, hi] = band.extentAlong(-0.5f * plate.barWidth, 0.5f * plate.barWidth);
    CAPTURE(lo);
    CAPTURE(hi);
    CHECK(covered(fit.spans, lo + 0.3f, hi - 0.3f));
    // A gap is a distance to the bone that is there: far under the search's reach.
    CHECK(fit.maxGapMm < limits.fitsMaxGap);
    CHECK(fit.maxPenetrationMm <= limits.fitsMaxPenetration);
    return fit;
}

// With small bends, all of the above is a plate that fits.
void checkFitsAcross(const TriMesh& bone, const test::ZigzagBand& band)
{
    const Fit fit = checkSpannedAcross(bone, band);
    for (const BridgeFit& bridge : fit.bridges) {
        CHECK(bridge.bendDeg < test::builtinCatalog().fit().fitsMaxBendDeg);
        CHECK_FALSE(bridge.atLimit);
    }
    CHECK_MESSAGE(fit.verdict == Verdict::Fits, (fit.reasons.empty() ? "" : fit.reasons.front()));
}

std::optional<Bone> sampleBone()
{
    const std::filesystem::path sample = PLATEFIT_SAMPLE_VOLUME;
    if (sample.empty() || !std::filesystem::exists(sample)) {
        MESSAGE("skipped: the sample skull is missing (Debian package libcgal-demo)");
        return std::nullopt;
    }
    Expected<Bone> bone = loadBone(SurfaceSource{sample, 1.0f, 2.9f});
    REQUIRE_MESSAGE(bone.ok(), (bone.ok() ? "" : bone.error()));
    return std::move(*bone);
}

// The front of the sample skull at (x, z), where a ray from the face (-y) meets it.
test::ZigzagBand bandOnSampleFront(const Surface& whole, float x, float z, glm::vec3 along)
{
    const auto hit = whole.pick({{x, -100.0f, z}, {0.0f, 1.0f, 0.0f}});
    REQUIRE(hit);
    test::ZigzagBand band = test::zigzagAt(hit->point, hit->normal, along);
    band.depth = 25.0f; // through the bone; the bone behind (the skull's back, its base) stays
    return band;
}

} // namespace

TEST_CASE("an M-4320 across a zigzag gap through the sample CT's forehead fits, the missing bone spanned")
{
    const auto bone = sampleBone();
    if (!bone) {
        return;
    }
    // The frontal bone at the midline (x = 120), 65 mm below the vertex: the
    // fracture runs across the forehead, the plate up it.
    const Surface& whole = *bone->surface;
    checkFitsAcross(whole.mesh(), bandOnSampleFront(whole, 120.0f, 160.0f, {0.0f, 0.0f, 1.0f}));
}

TEST_CASE(
    "across a zigzag gap through the sample CT's chin, the plate is 'check' for its bend alone, never a gap")
{
    const auto bone = sampleBone();
    if (!bone) {
        return;
    }
    // The chin's front at the midline; the fracture runs down it, the plate across.
    const Surface& whole = *bone->surface;
    const Fit fit =
        checkSpannedAcross(whole.mesh(), bandOnSampleFront(whole, 120.0f, 30.0f, {1.0f, 0.0f, 0.0f}));
    CHECK(fit.verdict == Verdict::Check);
    REQUIRE_FALSE(fit.reasons.empty());
    for (const std::string& reason : fit.reasons) {
        CAPTURE(reason);
        CHECK(reason.rfind("bridge ", 0) == 0);
        CHECK(reason.find(" bends ") != std::string::npos);
    }
}

TEST_CASE("an M-4320 across a zigzag gap in skull_yahoo's forehead fits, the missing bone spanned")
{
    const auto path = test::sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string() << " is absent");
        return;
    }
    Expected<LoadedMesh> loaded = loadMesh(path);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error());
    const auto skull = test::surfaceOf(loaded->mesh);
    // The frontal bone 45 mm below the vertex, at the midline, facing the face (-y).
    const Box bounds = skull->bounds();
    const glm::vec3 front{bounds.centre().x, bounds.min.y - 50.0f, bounds.max.z - 45.0f};
    const auto hit = skull->pick({front, {0.0f, 1.0f, 0.0f}});
    REQUIRE(hit);
    REQUIRE(test::degreesBetween(hit->normal, {0.0f, -1.0f, 0.0f}) < 45.0f);
    // The fracture runs up the forehead, the plate across it; the model is
    // solid, so the cut is a groove 6 mm deep.
    checkFitsAcross(loaded->mesh, test::zigzagAt(hit->point, hit->normal, {1.0f, 0.0f, 0.0f}));
}
