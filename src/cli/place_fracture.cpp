// Reading place's fracture options and placing its plates on the line.
#include "cli/detail/place_fracture.h"

#include <cmath>

#include "core/number_text.h"
#include "planning/fracture/fracture_plates.h"
#include "planning/pipeline/plate_report.h"

namespace platefit {

namespace {

Expected<std::vector<glm::vec3>> readPoints(const Arguments& arguments, const char* name)
{
    auto points = arguments.points(name, limits::kCoordinateMm);
    if (!points) {
        return points;
    }
    if (points->size() > limits::kMaxFracturePoints) {
        return fail("--" + std::string(name) + ": a line of at most " +
                    std::to_string(limits::kMaxFracturePoints) + " points, got " +
                    std::to_string(points->size()));
    }
    if (points->size() < 2) {
        return fail("--" + std::string(name) + ": a fracture line needs two or more points X,Y,Z:X,Y,Z");
    }
    return points;
}

} // namespace

Expected<std::optional<FractureRequest>> readFractureRequest(const Arguments& arguments)
{
    const bool across = arguments.value("across") != nullptr;
    const bool recorded = arguments.value("fracture") != nullptr;
    if (across && recorded) {
        return fail("--across and --fracture both give a fracture line: use one");
    }
    if (!across && !recorded) {
        if (arguments.value("parallel")) {
            return fail("--parallel places a second plate along a fracture line: give the line with --across "
                        "or --fracture");
        }
        return std::optional<FractureRequest>();
    }
    if (across && arguments.value("angle")) {
        return fail("--angle cannot be used with --across: the plate is aimed across the line");
    }
    FractureRequest request;
    request.placeAcross = across;
    auto points = readPoints(arguments, across ? "across" : "fracture");
    if (!points) {
        return Error{points.error()};
    }
    request.points = std::move(*points);
    if (arguments.value("parallel")) {
        const limits::Range& range = limits::kParallelMm;
        auto parallel = arguments.number("parallel", 0.0f, {-range.max, range.max, range.unit});
        if (!parallel) {
            return Error{parallel.error()};
        }
        if (!(std::abs(*parallel) >= range.min)) {
            return fail("--parallel: the second plate's distance along the line must be " +
                        numberText(range.min) + " to " + numberText(range.max) +
                        " mm either way (negative: toward the line's first point), not " +
                        numberText(*parallel));
        }
        request.parallel = *parallel;
    }
    return std::optional<FractureRequest>(std::move(request));
}

Expected<FracturePlacement> placeWithFracture(const Surface& surface, float maxSpan,
                                              const FractureRequest& request, const PlannedPlate& plate,
                                              bool centreGiven)
{
    auto lines = traceFractures(surface, {PlannedFracture{request.points}}, maxSpan);
    if (!lines) {
        return Error{lines.error()};
    }
    const FractureLine& line = lines->front();
    if (!line.hasDirection()) {
        return fail("fracture 1: its points snap to one point on the bone: give two or more apart");
    }
    FracturePlacement placement{PlannedFracture{line.points}, std::move(*lines), {}};
    PlannedPlate first = plate;
    first.across = 0;
    if (request.placeAcross) {
        const std::optional<glm::vec3> near = centreGiven ? std::optional(plate.centre) : std::nullopt;
        auto placed = plateAcross(plate, placement.lines.front(), 0, near);
        if (!placed) {
            return Error{placed.error()};
        }
        first = *placed;
    }
    placement.plates.push_back({first, request.placeAcross});
    if (request.parallel) {
        auto second = parallelPlate(first, placement.lines.front(), 0, *request.parallel);
        if (!second) {
            return Error{second.error()};
        }
        second->kept = first.kept;
        placement.plates.push_back({*second, true});
    }
    return placement;
}

void addFractureReport(nlohmann::json& report, const FracturePlacement& placement,
                       const std::vector<PlateGeometry>& built)
{
    if (placement.lines.empty()) {
        return;
    }
    const FractureLine& line = placement.lines.front();
    nlohmann::json points = nlohmann::json::array();
    for (const glm::vec3& p : line.points) {
        points.push_back({p.x, p.y, p.z});
    }
    report["fracture"] = {{"points", points}, {"length_mm", line.length()}, {"warnings", line.warnings}};
    if (built.size() > 1) {
        report["parallel"] = plateReport(placement.plates[1].plate, built[1]);
    }
}

} // namespace platefit
