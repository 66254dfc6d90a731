// The fracture options of `platefit place`: --across (place the plate across a
// line), --fracture (only record the line and count the plate's holes against
// it) and --parallel (the second plate of the pair). Read and checked here and
// turned into the plates to build, so place_command.cpp only calls them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"

namespace platefit {

inline constexpr std::array<OptionSpec, 3> kFractureOptions{
    {{"across", true}, {"fracture", true}, {"parallel", true}}};

struct FractureRequest {
    std::vector<glm::vec3> points; // as typed
    bool placeAcross = false;      // --across; false for --fracture, which only records the line
    std::optional<float> parallel; // --parallel: mm along the line (negative: toward its first point)
};

// Empty when none of the options is given. Fails, naming the option, on a bad
// point, a number out of range (limits.h), --across with --fracture, or --parallel
// without a line.
Expected<std::optional<FractureRequest>> readFractureRequest(const Arguments& arguments);

// One plate to build, and whether to centre it on a gap under it (a plate
// placed across a line is).
struct PlacePlate {
    PlannedPlate plate;
    bool centreOnGap = false;
};

// The line and the plates of a place with a fracture option.
struct FracturePlacement {
    PlannedFracture fracture;        // the points snapped to the bone, for the plan
    std::vector<FractureLine> lines; // the line traced: lines[0]
    std::vector<PlacePlate> plates;  // the first plate, then the parallel one
};

// `plate` as the command placed it (centre snapped, aimed by --angle); with
// --across it moves onto the line where it passes nearest the --center given
// (centreGiven), or to the line's middle. Fails when a point has no bone near
// it, the points snap to one, or the parallel plate falls past an end.
Expected<FracturePlacement> placeWithFracture(const Surface& surface, float maxSpan,
                                              const FractureRequest& request, const PlannedPlate& plate,
                                              bool centreGiven);

// Adds to the first plate's report the line, "fracture": {points (snapped),
// length_mm, warnings}, and the second plate's report, "parallel"; nothing
// without a line.
void addFractureReport(nlohmann::json& report, const FracturePlacement& placement,
                       const std::vector<PlateGeometry>& built);

} // namespace platefit
