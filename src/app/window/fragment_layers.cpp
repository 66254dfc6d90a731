// The selected fragment and the ghost on the GPU (see fragment_layers.h).
#include "app/window/detail/fragment_layers.h"

namespace platefit {

namespace {

bool samePlane(const std::optional<MirrorPlane>& a, const std::optional<MirrorPlane>& b)
{
    return a.has_value() == b.has_value() && (!a || (a->point == b->point && a->normal == b->normal));
}

} // namespace

Status FragmentLayers::sync(const AppState& state, const std::shared_ptr<const TriMesh>& selected,
                            const std::optional<MirrorPlane>& ghostPlane, bool holdGhost)
{
    if (selected != m_selectedSource) {
        ++m_version;
        m_selectedSource = selected;
        m_selected = GpuMesh();
        // Both sides: the bone seen through a hole shows its inside, and so must the tint.
        if (selected) {
            if (Status s = m_selected.upload(*selected, Faces::TwoSided); !s) {
                return s;
            }
        }
    }
    const auto& surface = state.bone().surface;
    if (!ghostPlane || !surface) {
        if (!m_ghost.empty()) {
            ++m_version;
        }
        m_ghost = GpuMesh();
        m_ghostSurface.reset();
        m_ghostPlane.reset();
        return Done{};
    }
    if (holdGhost && !m_ghost.empty()) {
        return Done{};
    }
    if (surface == m_ghostSurface && samePlane(ghostPlane, m_ghostPlane)) {
        return Done{};
    }
    ++m_version;
    m_ghostSurface = surface;
    m_ghostPlane = ghostPlane;
    // Outward, as the bone is; the renderer draws a ghost's front faces only, closed or not.
    return m_ghost.upload(mirroredMesh(surface->mesh(), *ghostPlane), Faces::ClosedOutward);
}

} // namespace platefit
