#include "planning/fit/detail/fracture_sides.h"

#include <limits>
#include <optional>

namespace platefit {

FractureSides holesAroundLine(const FractureLine& line, int index, const Implant& implant,
                              const std::vector<RingFit>& holes, float holeDiameter)
{
    FractureSides sides;
    sides.line = index;
    for (std::size_t i = 0; i < implant.rings.size(); ++i) {
        const glm::vec3& centre = implant.rings[i].centre;
        const std::optional<LinePoint> nearest = nearestOnLine(line, centre);
        const LineOffset offset = nearest ? offsetFromLine(*nearest, centre)
                                          : LineOffset{0, std::numeric_limits<float>::infinity()};
        const bool onBone = i < holes.size() && holes[i].onBone && offset.side != 0;
        sides.side.push_back(onBone ? offset.side : 0);
        sides.clearanceMm.push_back(offset.distance - 0.5f * holeDiameter);
        if (onBone) {
            (offset.side > 0 ? sides.left : sides.right) += 1;
        }
    }
    return sides;
}

} // namespace platefit
