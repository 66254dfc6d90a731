#include "planning/fit/detail/fracture_sides.h"

#include <algorithm>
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

FragmentScrews screwsPerFragment(const std::vector<RingFit>& holes, std::span<const std::uint32_t> fragmentOf)
{
    FragmentScrews screws;
    for (const RingFit& hole : holes) {
        const bool known = hole.onBone && hole.entryTriangle < fragmentOf.size();
        const std::uint32_t fragment = known ? fragmentOf[hole.entryTriangle] : 0;
        screws.fragment.push_back(fragment);
        if (fragment == 0) {
            continue;
        }
        const auto counted = std::find_if(screws.screws.begin(), screws.screws.end(),
                                          [&](const auto& entry) { return entry.first == fragment; });
        if (counted == screws.screws.end()) {
            screws.screws.emplace_back(fragment, 1);
        } else {
            ++counted->second;
        }
    }
    std::sort(screws.screws.begin(), screws.screws.end());
    return screws;
}

} // namespace platefit
