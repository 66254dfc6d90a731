// The bone as a plan has it: the scan split along the plan's lines that split
// it (bone_cut.h), then its fragments moved into place (fragment_poses.h).
// Plates are planned, fitted and exported on it; the CLI (plan_input) and the
// viewer (AppState) both make it here.
#pragma once

#include <span>
#include <vector>

#include "planning/fracture/fracture_plates.h"
#include "planning/fragments/bone_cut.h"

namespace platefit {

// A traced line as the cut takes it: its path's points and the bone's normals there.
CutLine cutLineOf(const FractureLine& line);

// The scanned bone split along every line of `fractures` that splits it, each
// traced on the scan (maxSpan: the catalog's path limit). A message names the
// line ("fracture 2: ..."). No such line: the bone itself.
Expected<Bone> splitBone(const Bone& scanned, const std::vector<PlannedFracture>& fractures, float maxSpan);

// Why a line drawn to split the bone that cuts none of it is refused (the CLI's
// --split, the viewer's Split); a plan holding one opens as it is.
inline constexpr const char* kSplitCutsNothing =
    "the line cuts nothing: draw it across the bone to its edges (the cut runs on 3 mm past its ends), "
    "or close it around a piece";
// Whether the split bone is cut anywhere the scanned one is not.
bool cutsAnything(const Bone& scanned, const Bone& split);

// The bone split as a plan's lines say, with its fragments in place.
Expected<Bone> plannedBone(const Bone& scanned, const std::vector<PlannedFracture>& fractures,
                           std::span<const FragmentPose> poses, float maxSpan);

} // namespace platefit
