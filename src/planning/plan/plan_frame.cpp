// Moving an older plan into LPS (see plan_frame.h).
#include "planning/plan/plan_frame.h"

namespace platefit {

std::optional<std::string> movePlanIntoLps(Plan& plan, const Bone& bone)
{
    if (plan.frameRecorded || !bone.volume || bone.volume->voxels->lpsFromFile == glm::vec3(1.0f)) {
        return std::nullopt;
    }
    const glm::vec3 signs = bone.volume->voxels->lpsFromFile; // a sign flip: a direction moves alike
    for (PlannedPlate& plate : plan.plates) {
        plate.centre *= signs;
        plate.direction *= signs;
        for (EditedMarker& marker : plate.markers) {
            marker.position *= signs;
        }
        for (ArmMarker& marker : plate.armMarkers) {
            marker.position *= signs;
        }
    }
    plan.frameRecorded = true;
    return "the plan was saved before platefit read '" + plan.meshPath.filename().string() +
           "' in LPS (+x the patient's left): its plates were moved from the file's frame into LPS";
}

} // namespace platefit
