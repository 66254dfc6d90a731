// Deterministic benchmark points (see bench_points.h).
#include "cli/bench/detail/bench_points.h"

#include <algorithm>
#include <utility>

#include "planning/pipeline/plate_pipeline.h"
#include "planning/plate/plate_path.h"

namespace platefit {

const PlateSpec& longestPlate(const Catalog& catalog)
{
    // Straight plates first: the baseline rows trace one straight path, and a
    // shaped plate is laid arm by arm (issue 22).
    return *std::max_element(
        catalog.plates().begin(), catalog.plates().end(), [](const PlateSpec& a, const PlateSpec& b) {
            return std::pair(a.straight(), a.overallLength()) < std::pair(b.straight(), b.overallLength());
        });
}

std::vector<Placement> benchPlacements(const Surface& surface, const Catalog& catalog, std::size_t maxPoints)
{
    const Box& bounds = surface.bounds();
    const PlateSpec& plate = longestPlate(catalog);
    std::vector<Placement> placements;
    for (int x = -1; x <= 1 && placements.size() < maxPoints; ++x) {
        for (int y = -1; y <= 1 && placements.size() < maxPoints; ++y) {
            for (int z = -1; z <= 1 && placements.size() < maxPoints; ++z) {
                if (x == 0 && y == 0 && z == 0) {
                    continue;
                }
                const glm::vec3 outward = glm::normalize(glm::vec3(x, y, z));
                const Ray ray{bounds.centre() + bounds.diagonal() * outward, -outward};
                const auto hit = surface.pick(ray);
                if (!hit) {
                    continue;
                }
                Placement placement{hit->point, hit->normal, directionFromAngle(hit->normal, 0.0f)};
                BaselineRequest request;
                request.placement = placement;
                request.halfLength = baselineHalfLength(plate);
                if (computeBaseline(surface, request).complete()) {
                    placements.push_back(placement);
                }
            }
        }
    }
    return placements;
}

} // namespace platefit
