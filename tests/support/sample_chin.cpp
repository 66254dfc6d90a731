// The sample skull with a gap cut through its chin (see sample_chin.h).
#include "support/sample_chin.h"

#include <doctest/doctest.h>

#include <filesystem>

#include "planning/bone/bone.h"
#include "support/bone_depth.h"

namespace platefit::test {

namespace {

constexpr float kMidline = 120.0f;
constexpr float kGapWidth = 2.0f;   // the slab removed, mm (the triangles are 3-4 mm: the gap is wider)
constexpr float kChinReach = 30.0f; // of the chin's middle: the bone behind it stays

} // namespace

glm::vec3 chinFront(const Surface& whole, float x, float z)
{
    const auto hit = whole.pick({{x, -100.0f, z}, {0.0f, 1.0f, 0.0f}});
    REQUIRE(hit);
    return hit->point;
}

std::optional<ChinGap> sampleChinGap()
{
    const std::filesystem::path sample = PLATEFIT_SAMPLE_VOLUME;
    if (sample.empty() || !std::filesystem::exists(sample)) {
        MESSAGE("skipped: the sample skull is missing (Debian package libcgal-demo)");
        return std::nullopt;
    }
    auto bone = loadBone(SurfaceSource{sample, 1.0f, 2.9f});
    REQUIRE_MESSAGE(bone.ok(), (bone.ok() ? "" : bone.error()));
    ChinGap chin;
    chin.whole = bone->surface;
    const glm::vec3 middle = chinFront(*chin.whole, kMidline, 30.0f);
    CutMesh cut = withoutSlab(chin.whole->mesh(), middle, {1.0f, 0.0f, 0.0f}, kGapWidth, kChinReach);
    chin.cut = std::move(cut.mesh);
    chin.halfGap = cut.halfGap;
    chin.line = {chinFront(*chin.whole, kMidline, 42.0f), middle, chinFront(*chin.whole, kMidline, 18.0f)};
    return chin;
}

} // namespace platefit::test
