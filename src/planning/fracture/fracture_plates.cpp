// Plates placed across fracture lines.
#include "planning/fracture/fracture_plates.h"

#include "core/number_text.h"

namespace platefit {

namespace {

Error noDirection(int index)
{
    return fail("fracture " + std::to_string(index + 1) +
                " has one point: a plate crosses a line of two or more");
}

// Across the line at `at`, the way nearer `previous`.
glm::vec3 acrossLike(const LinePoint& at, const glm::vec3& previous)
{
    const glm::vec3 across = acrossDirection(at);
    return glm::dot(across, previous) < 0.0f ? -across : across;
}

} // namespace

Expected<std::vector<FractureLine>>
traceFractures(const Surface& surface, const std::vector<PlannedFracture>& fractures, float maxSpan)
{
    std::vector<FractureLine> lines;
    for (std::size_t i = 0; i < fractures.size(); ++i) {
        auto line = traceFracture(surface, fractures[i].points, maxSpan);
        if (!line) {
            return fail("fracture " + std::to_string(i + 1) + ": " + line.error());
        }
        lines.push_back(std::move(*line));
    }
    return lines;
}

Expected<PlannedPlate> plateAcross(PlannedPlate plate, const FractureLine& line, int index,
                                   const std::optional<glm::vec3>& near)
{
    if (!line.hasDirection()) {
        return noDirection(index);
    }
    const LinePoint at = near ? *nearestOnLine(line, *near) : lineAt(line, 0.5f * line.length());
    plate.centre = at.p;
    plate.direction = acrossLike(at, plate.direction);
    plate.markers.clear();
    plate.armMarkers.clear();
    plate.across = index;
    return plate;
}

Expected<PlannedPlate> parallelPlate(const PlannedPlate& first, const FractureLine& line, int index,
                                     float offset)
{
    const std::optional<LinePoint> crossing = nearestOnLine(line, first.centre);
    if (!crossing) {
        return noDirection(index);
    }
    const float s = crossing->s + offset;
    if (s < 0.0f || s > line.length()) {
        return fail("fracture " + std::to_string(index + 1) + " is " + fixedText(line.length(), 1) +
                    " mm long: " + fixedText(std::abs(offset), 1) +
                    " mm along it from the plate is past its " + (offset < 0.0f ? "first" : "last") +
                    " point");
    }
    PlannedPlate second = first;
    const LinePoint at = lineAt(line, s);
    second.centre = at.p;
    second.direction = acrossLike(at, first.direction);
    second.markers.clear();
    second.armMarkers.clear();
    second.kept = false;
    second.across = index;
    return second;
}

} // namespace platefit
