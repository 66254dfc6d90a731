// The plate list's groups: the catalog's plates in the order the PLATE MODEL
// section shows them, so a surgeon finds the L plates beside each other and the
// straight ones first, as the catalog's "group" of each plate says.
#pragma once

#include <string>
#include <vector>

#include "planning/catalog/catalog.h"

namespace platefit {

struct PlateGroup {
    std::string name;                     // the catalog's: "straight", "L", "T/Y/X", "curved"
    std::string title;                    // as the list shows it: "Straight", "L-shaped"
    std::vector<const PlateSpec*> plates; // in catalog order
};

// straight, L, T/Y/X, curved, then any other group a user's catalog names (in
// the order it first appears); a group only when it has a plate. The pointers
// point into plates.
std::vector<PlateGroup> plateGroups(const std::vector<PlateSpec>& plates);

} // namespace platefit
