// Plans from before platefit read every CT volume in LPS: their positions are
// in the frame the volume's file gives (NIfTI's RAS, a RAS or LAS NRRD's), so on
// today's LPS surface their plates would land mirrored, on the other side of
// the head. Such a plan is moved into LPS once, when it is read with its bone.
#pragma once

#include <optional>
#include <string>

#include "planning/bone/bone.h"
#include "planning/plan/plan.h"

namespace platefit {

// Moves an older plan's positions (centres, directions, markers) into LPS as
// its bone's reader converted the volume, and says so; nothing for a plan that
// records its frame, or whose volume's frame was LPS already.
std::optional<std::string> movePlanIntoLps(Plan& plan, const Bone& bone);

} // namespace platefit
