// A surgeon's plan: the bone surface it was made on and its plates. Saved as JSON
// with a format version; saving writes a temporary file and renames it, so a
// crash never leaves half a plan.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/expected.h"
#include "planning/baseline.h"

namespace platefit {

struct PlannedPlate {
    std::string article;
    glm::vec3 center{0.0f};
    glm::vec3 direction{1.0f, 0.0f, 0.0f};
    std::vector<EditedMarker> markers;
    BaselineMethod method = BaselineMethod::Walk;
    float accuracy = 1.0f;
    bool kept = false; // false: the current plate being placed
};

struct Plan {
    static constexpr int formatVersion = 1;
    std::filesystem::path meshPath;
    std::string meshHash; // hex FNV-1a 64 of the file's bytes; empty when unknown
    float meshScale = 1.0f;
    std::string meshIso; // threshold when the source is a CT volume; empty for a surface file
    std::vector<PlannedPlate> plates;
};

// Hash of a file's contents as stored in a plan.
Expected<std::string> hashFile(const std::filesystem::path& path);

Status savePlan(const Plan& plan, const std::filesystem::path& path);
// A relative meshPath in the file is taken relative to the plan's folder.
Expected<Plan> loadPlan(const std::filesystem::path& path);

} // namespace platefit
