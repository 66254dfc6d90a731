// A plate's footprint's distance (plate_footprint.h): of many strips and
// discs, the least of their distances each alone, wherever the point is (the
// strips far from it passed over give the same), and the distances the
// header names for a point beside a strip, above it, and past its end.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "planning/template/plate_footprint.h"

using namespace platefit;

namespace {

// A footprint of one strip along +x from `from`, 1 mm each side, its normal +z.
FootprintStrip stripAt(const glm::vec3& from, float length)
{
    return {from, from + glm::vec3(length, 0.0f, 0.0f), {0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f}, 1.0f};
}

} // namespace

TEST_CASE("a footprint's distance is its nearest strip's or disc's, and as the header says")
{
    PlateFootprint one;
    one.strips.push_back(stripAt({0.0f, 0.0f, 0.0f}, 10.0f));
    CHECK(one.distance({5.0f, 4.0f, 0.0f}) == doctest::Approx(3.0f));                  // across: 4 - 1
    CHECK(one.distance({5.0f, 0.5f, 1.5f}) == doctest::Approx(0.0f));                  // within the depth
    CHECK(one.distance({5.0f, 0.0f, 5.0f}) == doctest::Approx(3.0f));                  // above: 5 - 2
    CHECK(one.distance({15.0f, 0.0f, 0.0f}) == doctest::Approx(5.0f));                 // past its end
    CHECK(one.distance({5.0f, 4.0f, 6.0f}) == doctest::Approx(5.0f));                  // 3 across, 4 above

    // A bent chain of 40 strips and 6 discs against each alone.
    PlateFootprint chain;
    std::vector<PlateFootprint> alone;
    for (int i = 0; i < 40; ++i) {
        const float angle = 0.15f * float(i);
        chain.strips.push_back(stripAt({30.0f * std::cos(angle), 30.0f * std::sin(angle), 0.5f * float(i)}, 3.0f));
        alone.push_back({});
        alone.back().strips.push_back(chain.strips.back());
    }
    for (int i = 0; i < 6; ++i) {
        const FootprintDisc disc{{10.0f * float(i), -20.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 2.5f};
        chain.discs.push_back(disc);
        alone.push_back({});
        alone.back().discs.push_back(disc);
    }
    std::mt19937 random(7);
    std::uniform_real_distribution<float> coordinate(-50.0f, 50.0f);
    for (int k = 0; k < 2000; ++k) {
        const glm::vec3 p(coordinate(random), coordinate(random), 0.5f * coordinate(random));
        float nearest = INFINITY;
        for (const PlateFootprint& part : alone) {
            nearest = std::min(nearest, part.distance(p));
        }
        CHECK(chain.distance(p) == nearest);
    }
}
