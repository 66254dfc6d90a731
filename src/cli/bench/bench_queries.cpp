// Query rows of the benchmark (see bench_queries.h).
#include "cli/bench/detail/bench_queries.h"

#include <cmath>
#include <optional>
#include <vector>

#include "core/stopwatch.h"

namespace platefit {

namespace {

constexpr int kBundles = 64;
constexpr int kSide = 4; // a bundle: kSide x kSide parallel rays, 1 mm apart (as under a ring)

// Bundles of parallel rays from a sphere about the surface's box toward
// points near its centre: directions spread evenly (a Fibonacci sphere), the
// same every run.
std::vector<Ray> raysAt(const Box& box)
{
    const float goldenTurn = 3.14159265f * (3.0f - std::sqrt(5.0f));
    std::vector<Ray> rays;
    for (int i = 0; i < kBundles; ++i) {
        const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(kBundles);
        const float r = std::sqrt(1.0f - z * z);
        const glm::vec3 outward(r * std::cos(goldenTurn * float(i)), r * std::sin(goldenTurn * float(i)), z);
        const glm::vec3 target = box.centre() + 0.2f * box.size() * glm::vec3(outward.y, outward.z, outward.x);
        const glm::vec3 origin = box.centre() + box.diagonal() * outward;
        const glm::vec3 direction = glm::normalize(target - origin);
        const glm::vec3 side = glm::normalize(glm::cross(direction, std::abs(direction.z) < 0.9f
                                                                        ? glm::vec3(0.0f, 0.0f, 1.0f)
                                                                        : glm::vec3(1.0f, 0.0f, 0.0f)));
        const glm::vec3 up = glm::cross(side, direction);
        for (int a = 0; a < kSide; ++a) {
            for (int b = 0; b < kSide; ++b) {
                rays.push_back({origin + float(a) * side + float(b) * up, direction});
            }
        }
    }
    return rays;
}

} // namespace

void benchQueries(const Surface& surface, const std::string& suffix, int runs, Timings& timings)
{
    const std::vector<Ray> rays = raysAt(surface.bounds());
    std::vector<std::optional<SurfaceHit>> hits(rays.size());
    std::vector<glm::vec3> nearby;
    for (int run = 0; run < runs; ++run) {
        const Stopwatch single;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            hits[i] = surface.pick(rays[i]);
        }
        timings.add(pickRow + suffix, single.elapsedMs());
        const Stopwatch packets;
        surface.pickMany(rays, hits);
        timings.add(packetRow + suffix, packets.elapsedMs());
    }
    for (const auto& hit : hits) {
        if (hit) {
            nearby.push_back(hit->point + 2.0f * hit->normal);
        }
    }
    for (int run = 0; run < runs; ++run) {
        const Stopwatch closest;
        for (const glm::vec3& p : nearby) {
            surface.closestPoint(p);
        }
        timings.add(closestRow + suffix, closest.elapsedMs());
    }
}

} // namespace platefit
