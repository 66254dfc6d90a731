// What the viewer is working on, without any window: the bone surface, the
// current plate being placed, the kept plates, the selection and the fracture
// lines. Every edit recomputes the current baseline at once (it is cheap) and
// bumps the plate's revision so the worker rebuilds its shell. A file that
// cannot be opened leaves everything as it was.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/model/implant_worker.h"
#include "app/model/plan_export.h"
#include "core/expected.h"
#include "planning/bone/bone.h"
#include "planning/fragments/fragment_poses.h"
#include "planning/fragments/mirror_alignment.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"

namespace platefit {

// One plate of the plan. Its geometry is held three times, each derived from
// another and refreshed in one place only:
// - `geometry`: the baseline (path, placement; no shell), computed on the UI
//   thread from `planned` for `revision` by AppState::edited, at every edit;
// - `built`: the worker's geometry (shell and fit) for `builtRevision`, which
//   lags `revision` until the worker catches up;
// - `implant`: `built`'s shell (null when it has none), sharing `built`'s
//   ownership, so the GPU mesh and the export need not reach through it.
// `built`, `implant`, `builtRevision` and `buildProblem` change together, only
// in setBuilt; a snapshot (undo) copies the slot whole, so they stay in step.
struct PlateSlot {
    int id = 0; // stable key for the worker and the GPU meshes
    PlannedPlate planned;
    bool placed = false;                        // has a centre on the bone
    std::uint64_t revision = 1;                 // bumped by every edit
    PlateGeometry geometry;                     // baseline (UI thread) for the current revision
    std::shared_ptr<const PlateGeometry> built; // the worker's: shell and fit, for builtRevision
    std::shared_ptr<const Implant> implant;     // built's shell (null when none), shared with it
    std::uint64_t builtRevision = 0;
    std::uint64_t submittedRevision = 0; // last revision handed to the worker
    std::string buildProblem;            // why the worker could not build it

    // The worker's geometry for this revision becomes `built` (and `implant`, `buildProblem`).
    void setBuilt(std::uint64_t revision, PlateGeometry geometry);
};

// The plan being edited as an undo step keeps it: the bone (its surface shared,
// so a step at another threshold holds the old surface without a copy) and
// every plate with its baseline and built shell, so going back rebuilds nothing.
// The plan's fracture lines are here too, and the one being drawn, so their
// edits are undone like any other (EditKind::FractureLine).
struct PlanSnapshot {
    Bone scanned; // as read, and as split and reduced
    Bone bone;
    std::vector<FragmentPose> fragments;
    PlateSlot current;
    std::vector<PlateSlot> kept;
    std::optional<std::size_t> selected;
    std::vector<PlannedFracture> fractures;
    std::optional<std::size_t> drawnLine;
};

// A plate's build handed to the worker: which plate (its id) at which revision.
struct PlateJobTicket {
    int id = 0;
    std::uint64_t revision = 0;
    PlateJob job;
};

class AppState {
public:
    explicit AppState(std::shared_ptr<const Catalog> catalog);

    const Catalog& catalog() const { return *m_catalog; }
    const std::shared_ptr<const Catalog>& sharedCatalog() const { return m_catalog; }

    // --- the bone
    bool hasBone() const { return m_bone.surface != nullptr; }
    const Bone& bone() const { return m_bone; }
    // Loads a surface (in the frame it is declared in) or a CT volume at iso; a
    // new bone starts a new plan.
    Status openBone(const std::filesystem::path& path, std::optional<float> iso = std::nullopt,
                    SurfaceSpace space = SurfaceSpace::Lps);
    // A bone already loaded (the viewer builds a volume's surface on a worker).
    void openBone(Bone bone);
    // The same bone at another threshold: every plate stays, its centre and
    // edited markers moved to the nearest point of the new surface (the
    // direction kept), its baseline traced again and its shell rebuilt.
    void replaceBone(Bone bone);

    // --- the bone's fragments (app_state_fragments.cpp)
    // Its pieces, the largest first, as findFragments numbers them (the same
    // for the bone as scanned and as reduced: a move keeps every triangle),
    // each described where it was scanned (its centre and box before its
    // pose's motion, where the poses start from), however the bone stands now.
    const std::vector<Fragment>& fragments() const;
    // Those moved into place, with their motion from the scan.
    const std::vector<FragmentPose>& fragmentPoses() const { return m_fragments; }
    // Moves fragment `index` (into fragments()) further by `motion` (the first
    // move builds a BVH per fragment, every later one only places them); every
    // placed plate is laid on the moved bone again.
    Status moveFragment(std::size_t index, const RigidMotion& motion);
    // Fragment `index` back where it was scanned.
    Status resetFragment(std::size_t index);
    // Moves fragment `index` onto the mirror image of the rest of the bone
    // (alignToMirror) across the bone's mid-sagittal plane (found once per
    // bone). Fails, changing nothing, when the alignment does.
    Expected<MirrorAlignment> alignFragmentToMirror(std::size_t index);
    // (These two: app_state_mirror.cpp.) The bone's mid-sagittal plane when
    // it is known (found for this bone already); none before.
    std::optional<MirrorPlane> knownMirrorPlane() const;
    // The plane, found now (findMirrorPlane) when it is not known yet, then kept for the bone.
    Expected<MirrorPlane> mirrorPlane();

    // --- plates
    const PlateSlot& current() const { return m_current; }
    const std::vector<PlateSlot>& kept() const { return m_kept; }
    std::optional<std::size_t> selected() const { return m_selected; }
    void select(std::optional<std::size_t> index);
    // Every plate that has a centre, kept first (the order of a saved plan).
    std::vector<const PlateSlot*> placedPlates() const;

    // The catalog's plate of the current slot; null when the catalog has none of its name.
    // (This and the three below: app_state_plates.cpp.)
    const PlateSpec* currentSpec() const;
    // Another plate of the catalog for the current slot, its centre, aim and
    // offset kept; its arm markers dropped (they name the old layout's holes).
    void setArticle(const std::string& article);
    // The current plate becomes its mirror image in the catalog (L4-left and
    // L4-right), as setArticle. Fails, changing nothing, for a plate with none:
    // "T5 has no mirror image in the catalog".
    Status mirrorPlate();
    // The compression bend of the current plate (PlannedPlate::offsetMm),
    // clamped to limits::kCompressionOffsetMm; a value that is not a number
    // changes nothing.
    void setOffset(float mm);
    // Moves the current plate's centre to (near) point; keeps its aim. The
    // plate is no longer slid along its path: its centre is where it was put.
    Status placeAt(const glm::vec3& point);
    // Slides the current plate along its path until the middle of the widest
    // span under it lies at the plate's middle (PlannedPlate::shift; turning it
    // later turns it about its centre, as placed). Empty when done or already so;
    // otherwise why not: "no gap under the plate".
    std::string centreOnGap();
    // Sets the aim as an angle about the centre normal (see directionFromAngle).
    void setAngle(float degrees);
    void turn(float degrees);
    float angle() const;
    // (These to hasEditedMarkers: app_state_markers.cpp.)
    // A dragged baseline marker: the baseline at arc length s passes through
    // position. Only a straight plate has baseline markers: ignored for another.
    void moveMarker(float s, const glm::vec3& position);
    // A shaped plate's arm end dragged: the arm ending at `hole` (0-based, an
    // arm end: armEndHoles) is traced through position. Ignored for a straight
    // plate or a hole that ends no arm.
    void moveArmMarker(int hole, const glm::vec3& position);
    // The current shaped plate's arm ends as they are drawn: a dragged one at
    // its marker, the others at their ring on the last shell built of this
    // plate (none before it is built); none for a straight plate.
    std::vector<ArmMarker> armMarkers() const;
    // Drops the dragged markers of either kind.
    void resetMarkers();
    bool hasEditedMarkers() const;
    // An edited marker is keyed by the arc length it was dragged from, but its
    // baseline sample carries the traced length to it: these map between the two.
    // The key of the marker at a baseline sample (the sample's own s when unedited).
    float markerKey(std::size_t sample) const;
    // The baseline samples of every edited marker (to be drawn however crowded).
    std::vector<std::size_t> editedSamples() const;

    // The current plate becomes a kept plate; a new one (same model) starts. False when unplaced.
    bool keep();
    void removeKept(std::size_t index);
    // A kept plate becomes the current one again; a placed current plate is kept in its stead.
    void makeCurrent(std::size_t index);

    // --- fracture lines (app_state_fractures.cpp)
    const std::vector<PlannedFracture>& fractures() const { return m_fractures; }
    // The lines traced on the bone, in plan order; none at all when a point of
    // one has no bone near it (a plan opened on another bone).
    const std::vector<FractureLine>& tracedLines() const { return *tracedFractures(); }
    // The line points are being added to; empty when none is (the next point starts one).
    std::optional<std::size_t> drawnLine() const { return m_drawnLine; }
    // Adds a point on the bone to the line being drawn, or starts a new line
    // with it. Fails, changing nothing, when it has no bone near it, is the
    // line's last point again, or the line is full (limits::kMaxFracturePoints).
    Status addFracturePoint(const glm::vec3& point);
    // The drawn line loses its last point; a line left with none is gone. False when none is drawn.
    bool removeFracturePoint();
    // The drawn line is finished (the next point starts another). Fails for a line of one point.
    Status endFractureLine();
    // Drawing stops (the Fracture tool is turned off): a drawn line of two
    // points or more is ended, one of a single point is removed. Says which,
    // or nothing when no line is drawn.
    enum class StoppedLine { None, Ended, Removed };
    StoppedLine stopDrawingLine();
    // A plate across the line deleted crosses none; those across later lines
    // keep theirs. Deleting a line that splits the bone joins its pieces again,
    // and leaves every fragment where it was scanned when the pieces change.
    void removeFracture(std::size_t index);
    // The bone split along line `index`, or no longer (planned_bone.h: on the
    // bone as scanned). Fails, changing nothing, while a fragment is moved
    // (splitting numbers the pieces anew), for a line of one point, a line that
    // cuts nothing, or when the cut fails; every placed plate is laid on the
    // split bone again.
    Status setSplitsBone(std::size_t index, bool splits);
    // The nearest line that passes within kFractureReachMm of point; empty when none does.
    std::optional<std::size_t> fractureNear(const glm::vec3& point) const;
    // The current plate onto the line at its point nearest `near`, aimed across
    // it and centred on a gap under it when there is one (see plateAcross).
    Status placeAcross(std::size_t line, const glm::vec3& near);
    // The current plate (which crosses a line) is kept and a second one of the
    // same model placed `offset` mm along the line from it (negative: toward the
    // line's first point), across the line there. Fails, changing nothing, past
    // an end of the line.
    Status addParallelPlate(float offset);

    // --- the worker
    // Plates whose shell is wanted and out of date, marked as submitted.
    // The current plate is wanted only when withCurrent (Show plate on).
    std::vector<PlateJobTicket> takeJobs(bool withCurrent);
    // False when the result is stale (an older revision or a plate that is gone).
    bool acceptResult(int id, std::uint64_t revision, PlateGeometry geometry);
    // True when a wanted shell is not built yet.
    bool building(bool withCurrent) const;

    // --- undo
    // Counts every change of the plan (an edit, an undo, opening one), so a
    // caller can tell whether an action changed it.
    std::uint64_t editCount() const { return m_edits; }
    PlanSnapshot snapshot() const;
    // The plan as a snapshot holds it (an undo or a redo); it counts as unsaved.
    void restore(PlanSnapshot snapshot);

    // --- files
    Plan toPlan() const;
    Status savePlan(const std::filesystem::path& path);
    // True when a placed plate would be lost: the plan changed since it was opened or saved.
    bool hasUnsavedChanges() const { return m_unsaved && !placedPlates().empty(); }
    // A plan opened from an autosave differs from its own file.
    void markUnsaved() { m_unsaved = true; }
    // Loads a plan and its bone (or the given bone instead of the plan's). A
    // warning (a bone that changed since the plan was saved) lands in *warning.
    Status openPlan(const std::filesystem::path& path,
                    const std::optional<std::filesystem::path>& boneOverride, std::string* warning);
    // What an export reads of the plan as it is now, to export from another
    // thread while the plan is edited (plan_export.h).
    PlanExport planExport() const;
    // <mesh folder>/<mesh stem>_plates.stl
    std::filesystem::path defaultExportPath() const;
    // <mesh folder>/<mesh stem>_template.stl
    std::filesystem::path defaultTemplatePath() const;

private:
    PlateSlot newSlot(const std::string& article);
    void edited(PlateSlot& slot);
    void planChanged();
    PlateSlot* findSlot(int id);
    Status applyPlan(const Plan& plan);
    // Every plate across one of the lines (an index; all of them when empty) is
    // measured again: its holes are counted against what the line is now.
    void linesChanged(std::optional<std::size_t> line);
    // A line of these points traced on the bone (fails when one has no bone near it).
    Expected<FractureLine> traceLine(const std::vector<glm::vec3>& points) const;
    // The bone's fragments at these poses (posedSurface), its plates laid on it again.
    Status poseFragments(std::vector<FragmentPose> poses);

    std::shared_ptr<const Catalog> m_catalog;
    // The bone as read, and as the plates sit on it: split along the lines that
    // split it and with the plan's fragments moved into place (plannedBone), as
    // m_fractures and m_fragments have them; saving keeps them.
    Bone m_scanned;
    Bone m_bone;
    // m_bone made again from the scan, as the lines and poses are now.
    Status rebuildPlannedBone();
    // As rebuildPlannedBone, and when the poses no longer fit the pieces they
    // are dropped, and when the lines cannot be traced they split it no more.
    void settlePlannedBone();
    // Every placed plate, where it was put, laid on the bone as it is now.
    void relayPlates();
    std::vector<FragmentPose> m_fragments;
    // The bone's pieces and its mirror plane, worked out once per bone: the
    // same source (a threshold of its own) and hash, with as many triangles.
    struct FragmentCache {
        SurfaceSource source;
        std::string hash;
        std::size_t triangles = 0;
        std::vector<Fragment> pieces;
        std::optional<MirrorPlane> plane;
        // fragmentNumbers of the pieces, made when a plate is first built on them.
        std::shared_ptr<const std::vector<std::uint32_t>> numbers;
    };
    mutable FragmentCache m_fragmentCache;
    // Each of the bone's triangles' fragment number, for the plates' fits.
    const std::shared_ptr<const std::vector<std::uint32_t>>& fragmentNumbersOfBone() const;
    PlateSlot m_current;
    std::vector<PlateSlot> m_kept;
    std::optional<std::size_t> m_selected;
    // The plan's fracture lines, kept as opened so that saving keeps them (and
    // the plates' `across` indices into them).
    std::vector<PlannedFracture> m_fractures;
    std::optional<std::size_t> m_drawnLine;
    // Those lines traced on the bone, for the plates' fits and the view: traced
    // again when the lines or the bone's surface change, on this thread (about
    // 0.1 ms a line of a few points on the sample skull, as cheap as a baseline,
    // and the view and a click near a line need them at once).
    struct TracedFractures {
        const Surface* surface = nullptr;
        std::vector<PlannedFracture> lines;
        std::shared_ptr<const std::vector<FractureLine>> traced;
    };
    mutable TracedFractures m_traced;
    const std::shared_ptr<const std::vector<FractureLine>>& tracedFractures() const;
    int m_nextId = 1;
    // Revisions are never reused, not even by a slot an undo brings back, so a
    // worker result for (id, revision) always belongs to the plate it is matched to.
    std::uint64_t m_lastRevision = 0;
    std::uint64_t m_edits = 0;
    bool m_unsaved = false; // an edit since the plan was opened or saved
};

} // namespace platefit
