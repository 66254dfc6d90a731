// --split X,Y,Z:X,Y,Z[:...]: a fracture line drawn across the bone, along
// which it is split before its fragments are listed or moved (fragments,
// reduce), for a crack the scan did not separate. Its points snap to the bone
// and are traced on it as a fracture line is (planning/plate/fracture.h).
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "cli/arguments.h"
#include "core/progress.h"
#include "planning/bone/bone.h"
#include "planning/plan/plan.h"

namespace platefit {

inline constexpr OptionSpec kSplitOption{"split", true};
// The option's help text, for a subcommand's usage.
std::string splitOptionHelp();

// The line --split gives, splits_bone set, as a plan records it; none without
// the option. A message names the option (a usage error).
Expected<std::optional<PlannedFracture>> splitLineOption(const Arguments& arguments);

// The bone split along the line; fails when it cannot be traced or cuts nothing.
Expected<Bone> splitAlong(const PlannedFracture& line, const Bone& scanned);

// The bone read from `source` (reporting to progress, when given; what loading noted printed to err) and split
// along the --split line when there is one; or the exit code to give and why
// (ExitBadInput: it cannot be read; ExitPlacementFailed: the line cannot split it).
struct SplitBone {
    std::optional<Bone> bone;
    int exitCode = 0;
    std::string problem;
};
SplitBone loadSplitBone(const SurfaceSource& source, const std::optional<PlannedFracture>& line, std::ostream& err,
                        Progress* progress);

} // namespace platefit
