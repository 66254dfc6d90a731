// Shared checks of the baseline tests (see baseline_checks.h).
#include "planning/baseline_checks.h"
#include "planning/plate/plate_path.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

namespace platefit::test {

std::shared_ptr<const Surface> surfaceOf(TriMesh mesh)
{
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(mesh)));
    REQUIRE(surface.ok());
    return *surface;
}

float degreesBetween(const glm::vec3& a, const glm::vec3& b)
{
    // atan2 keeps small angles exact, where acos of a dot product near 1 does not.
    return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

Baseline trace(const Surface& surface, glm::vec3 centre, glm::vec3 normal, glm::vec3 direction,
               BaselineMethod method, float halfLength)
{
    BaselineRequest request;
    request.placement = {centre, normal, direction};
    request.halfLength = halfLength;
    request.method = method;
    return computeBaseline(surface, request);
}

void checkWellFormed(const Surface& surface, const Baseline& baseline, float spacing, float tolerance,
                     float halfLength)
{
    REQUIRE(baseline.samples.size() >= 1);
    int centres = 0;
    for (std::size_t i = 0; i < baseline.samples.size(); ++i) {
        const BaselineSample& sample = baseline.samples[i];
        centres += sample.s == 0.0f;
        // Across a span the path runs straight over the gap, off the mesh.
        const bool overSpan =
            std::any_of(baseline.spans.begin(), baseline.spans.end(), [&](const Span& span) {
                return sample.s > span.fromS + 1e-4f && sample.s < span.toS - 1e-4f;
            });
        const auto onMesh = surface.closestPoint(sample.p, overSpan ? 100.0f : 1.0f);
        REQUIRE(onMesh);
        CHECK((overSpan || onMesh->distance < 0.01f));
        CHECK(glm::length(sample.n) == doctest::Approx(1.0f));
        if (i > 0) {
            const BaselineSample& previous = baseline.samples[i - 1];
            CHECK(sample.s > previous.s);
            CHECK(glm::distance(sample.p, previous.p) <= spacing + tolerance);
            if (baseline.complete()) {
                CHECK(sample.s - previous.s == doctest::Approx(spacing).epsilon(tolerance / spacing));
                CHECK(glm::distance(sample.p, previous.p) ==
                      doctest::Approx(spacing).epsilon(tolerance / spacing));
            }
        }
    }
    CHECK(centres == 1);
    if (baseline.complete()) {
        CHECK(baseline.samples.front().s <= -halfLength + 1e-4f);
        CHECK(baseline.samples.back().s >= halfLength - 1e-4f);
        CHECK_FALSE(baseline.end);
    }
}

} // namespace platefit::test
