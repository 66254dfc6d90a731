// The known groups come in the order of the plates' complexity; a user's own
// group name is shown after them rather than refused, since the list is only
// a way to find a plate.
#include "app/window/detail/plate_groups.h"

#include <algorithm>
#include <array>

namespace platefit {
namespace {

struct KnownGroup {
    const char* name;
    const char* title;
};

constexpr std::array knownGroups{
    KnownGroup{"straight", "Straight"},
    KnownGroup{"L", "L-shaped"},
    KnownGroup{"T/Y/X", "T, Y and X"},
    KnownGroup{"curved", "Curved"},
};

} // namespace

std::vector<PlateGroup> plateGroups(const std::vector<PlateSpec>& plates)
{
    std::vector<PlateGroup> groups;
    for (const KnownGroup& known : knownGroups) {
        groups.push_back({known.name, known.title, {}});
    }
    for (const PlateSpec& plate : plates) {
        auto group = std::find_if(groups.begin(), groups.end(),
                                  [&](const PlateGroup& g) { return g.name == plate.group; });
        if (group == groups.end()) {
            groups.push_back({plate.group, plate.group.empty() ? "Other" : plate.group, {}});
            group = groups.end() - 1;
        }
        group->plates.push_back(&plate);
    }
    std::erase_if(groups, [](const PlateGroup& g) { return g.plates.empty(); });
    return groups;
}

} // namespace platefit
