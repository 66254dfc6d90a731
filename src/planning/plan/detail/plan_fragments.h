// A plan's moved fragments on disk: "fragments": [{"select": {"piece": K,
// "triangles": N}, "transform": [[4 numbers] x 4]}], the piece numbered from 1
// (the bone's largest), its triangles as they were when it was moved, and the
// rigid motion row-major in mm. Written only when a fragment is moved, so a
// plan without any reads as before.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/expected.h"
#include "planning/fragments/fragment_poses.h"
#include "planning/plan/detail/json_fields.h"

namespace platefit {

// The document's "fragments" (absent: none), every field checked.
Expected<std::vector<FragmentPose>> readFragmentPoses(const JsonFieldReader& reader,
                                                      const nlohmann::json& document);

nlohmann::json fragmentPosesJson(const std::vector<FragmentPose>& poses);

} // namespace platefit
