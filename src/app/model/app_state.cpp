// Editing plates: every change recomputes the current baseline on this thread
// and bumps the revision the worker's results are matched against.
#include "app/model/app_state.h"

#include <algorithm>
#include <utility>

namespace platefit {

AppState::AppState(std::shared_ptr<const Catalog> catalog)
    : m_catalog(std::move(catalog)), m_current(newSlot(""))
{
}

PlateSlot AppState::newSlot(const std::string& article)
{
    PlateSlot slot;
    slot.id = m_nextId++;
    slot.revision = ++m_lastRevision;
    bool known = m_catalog->find(article) != nullptr;
    slot.planned.id = known || m_catalog->plates().empty() ? article : m_catalog->plates().front().id;
    return slot;
}

void AppState::planChanged()
{
    m_unsaved = true;
    ++m_edits;
}

void AppState::edited(PlateSlot& slot)
{
    planChanged();
    slot.revision = ++m_lastRevision;
    if (slot.placed && hasBone()) {
        slot.geometry = computePlate(*m_bone.surface, *m_catalog, slot.planned, false);
    } else {
        slot.geometry = {};
    }
}

Status AppState::openBone(const std::filesystem::path& path, std::optional<float> iso, SurfaceSpace space)
{
    auto bone = loadBone(SurfaceSource{path, 1.0f, iso, 1, false, space});
    if (!bone) {
        return fail(bone.error());
    }
    openBone(std::move(*bone));
    return Done{};
}

void AppState::openBone(Bone bone)
{
    m_scanned = bone;
    m_bone = std::move(bone);
    m_fragments.clear();
    m_kept.clear();
    m_fractures.clear();
    m_drawnLine.reset();
    m_selected.reset();
    m_current = newSlot(m_current.planned.id);
    m_unsaved = false;
    ++m_edits;
}

void AppState::replaceBone(Bone bone)
{
    bone.hash = m_bone.hash; // the same input, hashed when it was first read
    m_scanned = std::move(bone);
    // The bone is split and its fragments move with the new surface while its
    // pieces are the same; another threshold that makes other pieces leaves
    // them where they were scanned, and one the lines cannot be traced on leaves it whole.
    settlePlannedBone();
    planChanged(); // the plan records the threshold, with or without plates
    const float gapReach = 0.5f * m_catalog->path().maxSpan;
    // A point in a gap stays in it, at the new surface's level around it.
    auto inGap = [&](const glm::vec3& point) -> std::optional<OuterHit> {
        auto outer = snapToOuterSurface(*m_bone.surface, point, "", gapReach);
        return outer && outer->inGap ? std::optional(*outer) : std::nullopt;
    };
    auto resnap = [&](PlateSlot& slot) {
        if (!slot.placed) {
            return;
        }
        PlannedPlate& planned = slot.planned;
        // The nearest point however far: a new threshold can move the surface by
        // more than the reach of a centre typed in by hand.
        if (auto gap = inGap(planned.centre)) {
            planned.centre = gap->point;
            planned.direction = reprojectDirection(planned.direction, gap->normal);
        } else if (auto nearest = m_bone.surface->closestPoint(planned.centre)) {
            if (auto placement = placeOnSurface(*m_bone.surface, nearest->point, planned.direction)) {
                planned.centre = placement->centre;
                planned.direction = placement->direction;
            }
        }
        auto toSurface = [&](glm::vec3& point) {
            if (auto hit = m_bone.surface->closestPoint(point)) {
                point = hit->point;
            }
        };
        for (EditedMarker& marker : planned.markers) {
            toSurface(marker.position);
        }
        for (ArmMarker& marker : planned.armMarkers) {
            toSurface(marker.position);
        }
        edited(slot);
    };
    for (PlateSlot& slot : m_kept) {
        resnap(slot);
    }
    resnap(m_current);
    // The lines follow too, or a point off the new surface would leave every line untraced.
    for (PlannedFracture& line : m_fractures) {
        for (glm::vec3& point : line.points) {
            if (auto gap = inGap(point)) {
                point = gap->point;
            } else if (auto hit = m_bone.surface->closestPoint(point)) {
                point = hit->point;
            }
        }
    }
}

void AppState::select(std::optional<std::size_t> index)
{
    m_selected = index && *index < m_kept.size() ? index : std::nullopt;
}

std::vector<const PlateSlot*> AppState::placedPlates() const
{
    std::vector<const PlateSlot*> plates;
    for (const PlateSlot& slot : m_kept) {
        plates.push_back(&slot);
    }
    if (m_current.placed) {
        plates.push_back(&m_current);
    }
    return plates;
}

Status AppState::placeAt(const glm::vec3& point)
{
    if (!hasBone()) {
        return fail("open a bone surface first");
    }
    auto placement =
        placeOnSurface(*m_bone.surface, point, m_current.planned.direction, 0.5f * m_catalog->path().maxSpan);
    if (!placement) {
        return fail(placement.error());
    }
    m_current.planned.centre = placement->centre;
    m_current.planned.direction = placement->direction;
    m_current.planned.markers.clear(); // edits belong to the old position
    m_current.planned.armMarkers.clear();
    m_current.planned.shift = 0.0f;   // the plate's centre is where it was put
    m_current.planned.across.reset(); // placed here, it crosses no line (placeAcross puts it on one)
    m_current.placed = true;
    edited(m_current);
    return Done{};
}

std::string AppState::centreOnGap()
{
    if (!m_current.placed || !hasBone()) {
        return "no plate to centre: Alt+click on the bone to place one";
    }
    const PlateGeometry centred =
        computePlate(*m_bone.surface, *m_catalog, m_current.planned, PlateRequest{false, true});
    if (!centred.problem.empty() || !centred.warning.empty()) {
        return !centred.warning.empty() ? centred.warning : centred.problem;
    }
    if (centred.shift != m_current.planned.shift) {
        m_current.planned.shift = centred.shift;
        edited(m_current);
    }
    return "";
}

float AppState::angle() const
{
    return angleOfDirection(m_current.geometry.placement.normal, m_current.planned.direction);
}

void AppState::setAngle(float degrees)
{
    if (!m_current.placed) {
        return;
    }
    m_current.planned.direction = directionFromAngle(m_current.geometry.placement.normal, degrees);
    m_current.planned.markers.clear(); // a new aim makes the old edits meaningless
    m_current.planned.armMarkers.clear();
    edited(m_current);
}

void AppState::turn(float degrees) { setAngle(angle() + degrees); }

bool AppState::keep()
{
    if (!m_current.placed) {
        return false;
    }
    PlateSlot next = newSlot(m_current.planned.id);
    next.planned.direction = m_current.planned.direction;
    m_current.planned.kept = true;
    m_kept.push_back(std::move(m_current));
    m_current = std::move(next);
    m_selected.reset();
    planChanged();
    return true;
}

void AppState::removeKept(std::size_t index)
{
    if (index >= m_kept.size()) {
        return;
    }
    m_kept.erase(m_kept.begin() + static_cast<std::ptrdiff_t>(index));
    planChanged();
    if (m_selected && *m_selected == index) {
        m_selected.reset();
    } else if (m_selected && *m_selected > index) {
        --*m_selected;
    }
}

void AppState::makeCurrent(std::size_t index)
{
    if (index >= m_kept.size()) {
        return;
    }
    PlateSlot chosen = std::move(m_kept[index]);
    m_kept.erase(m_kept.begin() + static_cast<std::ptrdiff_t>(index));
    if (m_current.placed) {
        m_current.planned.kept = true;
        m_kept.push_back(std::move(m_current));
    }
    chosen.planned.kept = false;
    m_current = std::move(chosen);
    m_selected.reset();
    planChanged();
}

PlanSnapshot AppState::snapshot() const
{
    return {m_scanned, m_bone, m_fragments, m_current, m_kept, m_selected, m_fractures, m_drawnLine};
}

void AppState::restore(PlanSnapshot snapshot)
{
    m_scanned = std::move(snapshot.scanned);
    m_bone = std::move(snapshot.bone);
    m_fragments = std::move(snapshot.fragments);
    m_current = std::move(snapshot.current);
    m_kept = std::move(snapshot.kept);
    m_selected = snapshot.selected;
    m_fractures = std::move(snapshot.fractures);
    m_drawnLine = snapshot.drawnLine;
    // A build handed out for a slot may have been dropped as stale while the
    // plan moved on: whatever is not built is handed out again.
    m_current.submittedRevision = m_current.builtRevision;
    for (PlateSlot& slot : m_kept) {
        slot.submittedRevision = slot.builtRevision;
    }
    planChanged();
}

std::vector<PlateJobTicket> AppState::takeJobs(bool withCurrent)
{
    std::vector<PlateJobTicket> jobs;
    auto want = [&](PlateSlot& slot) {
        if (slot.placed && slot.submittedRevision != slot.revision && hasBone()) {
            slot.submittedRevision = slot.revision;
            jobs.push_back({slot.id, slot.revision,
                            PlateJob{m_bone.surface, m_catalog, slot.planned, tracedFractures(),
                                     fragmentNumbersOfBone()}});
        }
    };
    for (PlateSlot& slot : m_kept) {
        want(slot);
    }
    if (withCurrent) {
        want(m_current);
    }
    return jobs;
}

PlateSlot* AppState::findSlot(int id)
{
    if (m_current.id == id) {
        return &m_current;
    }
    auto found = std::find_if(m_kept.begin(), m_kept.end(), [id](const PlateSlot& s) { return s.id == id; });
    return found == m_kept.end() ? nullptr : &*found;
}

bool AppState::acceptResult(int id, std::uint64_t revision, PlateGeometry geometry)
{
    PlateSlot* slot = findSlot(id);
    if (slot == nullptr || slot->revision != revision) {
        return false;
    }
    slot->setBuilt(revision, std::move(geometry));
    return true;
}

void PlateSlot::setBuilt(std::uint64_t revision, PlateGeometry geometry)
{
    buildProblem = geometry.problem;
    built = std::make_shared<const PlateGeometry>(std::move(geometry));
    implant = built->implant ? std::shared_ptr<const Implant>(built, &*built->implant) : nullptr;
    builtRevision = revision;
}

bool AppState::building(bool withCurrent) const
{
    auto stale = [](const PlateSlot& s) { return s.placed && s.builtRevision != s.revision; };
    return std::any_of(m_kept.begin(), m_kept.end(), stale) || (withCurrent && stale(m_current));
}

} // namespace platefit
