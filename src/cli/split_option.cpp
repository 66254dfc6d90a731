#include "cli/detail/split_option.h"

#include "cli/detail/input_surface.h"
#include "planning/catalog/catalog.h"
#include "planning/fracture/planned_bone.h"
#include "planning/pipeline/exit_codes.h"

namespace platefit {

std::string splitOptionHelp()
{
    return R"(  --split X,Y,Z:X,Y,Z[:...]
                      first split the bone along this fracture line (two or more
                      points on the bone, each snapped to it): the surface swept
                      from the line through the bone along its normals cuts it,
                      for a crack the scan did not separate. Draw it across the
                      bone to its edges (the cut runs on 3 mm past its ends), or
                      close it around a piece (its last point its first)
)";
}

Expected<std::optional<PlannedFracture>> splitLineOption(const Arguments& arguments)
{
    if (!arguments.value(kSplitOption.name)) {
        return std::optional<PlannedFracture>();
    }
    auto points = arguments.points(kSplitOption.name, limits::kCoordinateMm);
    if (!points) {
        return fail(points.error());
    }
    if (points->size() < 2 || points->size() > limits::kMaxFracturePoints) {
        return fail("--split: a line of 2 to " + std::to_string(limits::kMaxFracturePoints) +
                    " points X,Y,Z:X,Y,Z[:...], got " + std::to_string(points->size()));
    }
    return std::optional<PlannedFracture>(PlannedFracture{*points, true});
}

Expected<Bone> splitAlong(const PlannedFracture& line, const Bone& scanned)
{
    auto catalog = Catalog::builtin();
    if (!catalog) {
        return fail(catalog.error());
    }
    auto split = splitBone(scanned, {line}, catalog->path().maxSpan);
    if (!split) {
        return fail("--split: " + split.error());
    }
    if (!cutsAnything(scanned, *split)) {
        return fail(std::string("--split: ") + kSplitCutsNothing);
    }
    return split;
}

SplitBone loadSplitBone(const SurfaceSource& source, const std::optional<PlannedFracture>& line, std::ostream& err,
                        Progress* progress)
{
    auto scanned = loadBone(source, progress);
    if (!scanned) {
        return {std::nullopt, ExitBadInput, scanned.error()};
    }
    printLoadWarnings(scanned->report, err);
    if (!line) {
        return {std::move(*scanned), ExitOk, {}};
    }
    auto split = splitAlong(*line, *scanned);
    if (!split) {
        return {std::nullopt, ExitPlacementFailed, split.error()};
    }
    return {std::move(*split), ExitOk, {}};
}

} // namespace platefit
