// The viewer's files: plans in and out, and what an export of the plan reads.
// Nothing in the state changes until a file has been read completely and checked.
#include <string>
#include <utility>

#include "app/model/app_state.h"

#include "planning/fracture/fracture_plates.h"
#include "planning/fracture/planned_bone.h"
#include "planning/plan/plan_frame.h"

namespace platefit {
Plan AppState::toPlan() const
{
    Plan plan;
    recordBone(plan, m_bone);
    if (!plan.meshPath.empty()) {
        plan.meshPath = std::filesystem::absolute(plan.meshPath);
    }
    for (const PlateSlot* slot : placedPlates()) {
        plan.plates.push_back(slot->planned);
    }
    plan.fractures = m_fractures;
    plan.fragments = m_fragments;
    return plan;
}

Status AppState::savePlan(const std::filesystem::path& path)
{
    if (!hasBone()) {
        return fail("nothing to save: no bone surface is open");
    }
    Status saved = platefit::savePlan(toPlan(), path);
    if (saved) {
        m_unsaved = false;
    }
    return saved;
}

Status AppState::openPlan(const std::filesystem::path& path,
                          const std::optional<std::filesystem::path>& boneOverride, std::string* warning)
{
    auto plan = loadPlan(path);
    if (!plan) {
        return fail(plan.error());
    }
    for (const PlannedPlate& plate : plan->plates) {
        if (m_catalog->find(plate.id) == nullptr) {
            return fail("plan '" + path.string() + "' names plate '" + plate.id +
                        "', which is not in the catalog");
        }
    }
    if (const std::optional<std::string> problem = armMarkersProblem(*plan, *m_catalog)) {
        return fail("plan '" + path.string() + "': " + *problem);
    }
    // Another bone file keeps the plan's threshold and extraction but not its scale.
    SurfaceSource source = surfaceSourceOf(*plan);
    if (boneOverride) {
        source.path = *boneOverride;
        source.scale = 1.0f;
    }
    const std::filesystem::path& bonePath = source.path;
    if (bonePath.empty()) {
        return fail("plan '" + path.string() + "' names no bone surface");
    }
    const bool sameBone = hasBone() && source == m_scanned.source;
    Bone bone = m_scanned;
    if (!sameBone) {
        auto loaded = loadBone(source);
        if (!loaded) {
            return fail("plan '" + path.string() + "': " + loaded.error());
        }
        bone = std::move(*loaded);
    }
    if (!boneOverride) {
        const auto changed = boneChangedWarning(*plan, bone);
        const auto moved = movePlanIntoLps(*plan, bone);
        if (warning != nullptr) {
            *warning = changed && moved ? *changed + "; " + *moved : changed.value_or(moved.value_or(""));
        }
    }
    auto planned = plannedBone(bone, plan->fractures, plan->fragments, m_catalog->path().maxSpan);
    if (!planned) {
        return fail("plan '" + path.string() + "': " + planned.error());
    }
    m_scanned = std::move(bone);
    m_bone = std::move(*planned);
    m_fragments = plan->fragments;
    return applyPlan(*plan);
}

Status AppState::applyPlan(const Plan& plan)
{
    m_kept.clear();
    m_selected.reset();
    m_fractures = plan.fractures;
    m_drawnLine.reset();
    m_current = newSlot(m_current.planned.id);
    bool haveCurrent = false;
    for (const PlannedPlate& planned : plan.plates) {
        bool asCurrent = !planned.kept && !haveCurrent;
        PlateSlot slot = newSlot(planned.id);
        slot.planned = planned;
        slot.planned.kept = !asCurrent;
        slot.placed = true;
        edited(slot);
        if (asCurrent) {
            m_current = std::move(slot);
            haveCurrent = true;
        } else {
            m_kept.push_back(std::move(slot));
        }
    }
    m_unsaved = false; // as it is on disk
    return Done{};
}

namespace {

// <mesh folder>/<mesh stem><suffix>.stl, or <suffix without its _>.stl without a bone.
std::filesystem::path besideBone(const std::filesystem::path& bone, const std::string& suffix)
{
    if (bone.empty()) {
        return suffix.substr(1) + ".stl";
    }
    return bone.parent_path() / (bone.stem().string() + suffix + ".stl");
}

} // namespace

std::filesystem::path AppState::defaultExportPath() const
{
    return besideBone(m_bone.source.path, "_plates");
}

std::filesystem::path AppState::defaultTemplatePath() const
{
    return besideBone(m_bone.source.path, "_template");
}

const std::shared_ptr<const std::vector<FractureLine>>& AppState::tracedFractures() const
{
    if (!m_traced.traced || m_traced.surface != m_bone.surface.get() || m_traced.lines != m_fractures) {
        // A line with no bone near a point (a plan opened on another bone) is
        // left out: its plates then say their screws per side are not counted.
        auto traced = m_bone.surface ? traceFractures(*m_bone.surface, m_fractures, m_catalog->path().maxSpan)
                                     : Expected<std::vector<FractureLine>>(std::vector<FractureLine>{});
        m_traced = {m_bone.surface.get(), m_fractures,
                    std::make_shared<const std::vector<FractureLine>>(traced ? std::move(*traced)
                                                                             : std::vector<FractureLine>{})};
    }
    return m_traced.traced;
}

PlanExport AppState::planExport() const
{
    PlanExport plan{m_bone, m_catalog, {}, tracedFractures()};
    for (const PlateSlot* slot : placedPlates()) {
        const bool built = slot->built && slot->builtRevision == slot->revision;
        plan.plates.push_back({slot->planned, built ? slot->built : nullptr});
    }
    return plan;
}

} // namespace platefit
