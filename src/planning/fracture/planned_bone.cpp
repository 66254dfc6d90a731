#include "planning/fracture/planned_bone.h"

namespace platefit {

CutLine cutLineOf(const FractureLine& line)
{
    CutLine cut;
    for (const BaselineSample& sample : line.path) {
        cut.points.push_back(sample.p);
        cut.normals.push_back(sample.n);
    }
    return cut;
}

Expected<Bone> splitBone(const Bone& scanned, const std::vector<PlannedFracture>& fractures, float maxSpan)
{
    std::vector<CutLine> cuts;
    for (std::size_t i = 0; i < fractures.size(); ++i) {
        if (!fractures[i].splitsBone) {
            continue;
        }
        auto line = traceFracture(*scanned.surface, fractures[i].points, maxSpan);
        if (!line) {
            return fail("fracture " + std::to_string(i + 1) + ": " + line.error());
        }
        if (!line->hasDirection()) {
            return fail("fracture " + std::to_string(i + 1) + " has one point: the bone is split along a line of two or more");
        }
        cuts.push_back(cutLineOf(*line));
    }
    return cutBone(scanned, cuts);
}

bool cutsAnything(const Bone& scanned, const Bone& split)
{
    return split.mesh().triangles.size() != scanned.mesh().triangles.size();
}

Expected<Bone> plannedBone(const Bone& scanned, const std::vector<PlannedFracture>& fractures,
                           std::span<const FragmentPose> poses, float maxSpan)
{
    auto split = splitBone(scanned, fractures, maxSpan);
    if (!split) {
        return split;
    }
    return reducedBone(*split, poses);
}

} // namespace platefit
