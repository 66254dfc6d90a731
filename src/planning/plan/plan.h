// A surgeon's plan: the bone surface it was made on and its plates. Saved as JSON
// with a format version; saving writes a temporary file and renames it, so a
// crash never leaves half a plan.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "planning/bone/bone.h"
#include "planning/fragments/fragment_poses.h"
#include "planning/plate/baseline.h"
#include "planning/plate/shaped_implant.h"

namespace platefit {

struct PlannedPlate {
    std::string id; // the catalog's id of the plate, or its article number
    glm::vec3 centre{0.0f};
    glm::vec3 direction{1.0f, 0.0f, 0.0f};
    std::vector<EditedMarker> markers; // a straight plate's (a shaped plate's builder takes none)
    BaselineMethod method = BaselineMethod::Walk;
    float accuracy = 1.0f;
    bool kept = false; // false: the current plate being placed
    // Arc length along the plate's path from `centre` to the plate's centre (it
    // was slid along its path: Centre on gap); 0 puts the plate's centre on
    // `centre`. The centre stays where it was clicked, on bone, since the plate's
    // own centre may lie over the gap; saved as "shift_mm" when not 0.
    float shift = 0.0f; // within limits::kPlateShiftMm
    // The fracture line the plate crosses (an index into Plan::fractures): its
    // holes are counted on each side of it. Empty: none.
    std::optional<int> across = std::nullopt;
    // The compression bend: the plate's middle (over the fracture line it
    // crosses, or its own middle) stands this far off the bone, its end holes
    // on it; 0 to limits::kCompressionOffsetMm. Saved as "offset_mm" when not 0.
    float offsetMm = 0.0f;
    // A shaped plate's dragged arm ends (a straight plate takes none), saved
    // as "arm_markers" when there are any, holes numbered from 1.
    std::vector<ArmMarker> armMarkers = {};
};

// A fracture line as drawn: its points on the bone, in order (fracture.h traces it).
struct PlannedFracture {
    std::vector<glm::vec3> points;
    // The bone is split along it (bone_cut.h), on the bone as scanned, before
    // any fragment is moved: saved as "splits_bone" when true.
    bool splitsBone = false;

    bool operator==(const PlannedFracture&) const = default;
};

struct Plan {
    // 2: fracture lines and the line each plate crosses; version-1 plans read with none.
    // 3: a plate is named by "plate" (its catalog id; "article" before, still
    // read) and may carry "offset_mm" (its compression bend) and "arm_markers"
    // (a shaped plate's dragged arm ends, read with none before); the plan may
    // carry "fragments" (the bone's pieces moved into place, read with none before),
    // and a fracture line "splits_bone" (false before).
    static constexpr int formatVersion = 3;
    std::filesystem::path meshPath;
    std::string meshHash; // hashBoneSource of the surface's input; empty when unknown
    float meshScale = 1.0f;
    std::optional<float> meshIso; // bone threshold when the source is a CT volume; empty for a surface file
    // How a volume's surface was extracted: the plates sit on that surface, so it
    // is rebuilt the same way (another step or piece choice moves or drops bone).
    int meshStep = 1;
    bool meshAllPieces = false;
    // The frame the surface file was declared in (a RAS surface is mirrored to
    // LPS when read), so the plan reopens it the same way.
    SurfaceSpace meshSpace = SurfaceSpace::Lps;
    // False for a plan saved before the frame was recorded: its positions are in
    // the frame its volume's file gives (see movePlanIntoLps).
    bool frameRecorded = true;
    std::vector<PlannedPlate> plates;
    std::vector<PlannedFracture> fractures;
    // The bone's fragments moved into place (none: planned on the bone as
    // scanned); the plates sit on the reduced bone (reducedBone).
    std::vector<FragmentPose> fragments;
};

// The bone surface a plan's plates were placed on, as the loaders take it.
SurfaceSource surfaceSourceOf(const Plan& plan);
// Records source in the plan's mesh fields, with the hash of what it was read
// from when it was read (empty: unknown), so that a large DICOM series is not
// read again for every save.
void recordSurfaceSource(Plan& plan, const SurfaceSource& source, std::string hash);
// The same for a bone as it was loaded.
void recordBone(Plan& plan, const Bone& bone);

Status savePlan(const Plan& plan, const std::filesystem::path& path);
// A relative meshPath in the file is taken relative to the plan's folder.
Expected<Plan> loadPlan(const std::filesystem::path& path);

} // namespace platefit
