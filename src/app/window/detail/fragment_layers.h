// The bone's fragments on the GPU for the 3D view: the selected fragment's
// triangles (drawn over the bone, tinted) and the bone mirrored across its
// mid-sagittal plane (the ghost), each uploaded again only when what it shows
// changed. While a fragment is dragged the ghost waits: the mirror of the rest
// of the bone is what a fragment is aligned to, and it does not move.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "app/model/app_state.h"
#include "core/expected.h"
#include "render/gpu_mesh.h"

namespace platefit {

class FragmentLayers {
public:
    // selected: the selected fragment's mesh (none: no tint); ghostPlane: the
    // plane to mirror the bone across (none: no ghost); holdGhost: keep the
    // ghost as it is. Fails when the GPU cannot take a mesh.
    Status sync(const AppState& state, const std::shared_ptr<const TriMesh>& selected,
                const std::optional<MirrorPlane>& ghostPlane, bool holdGhost);

    const GpuMesh* selected() const { return m_selected.empty() ? nullptr : &m_selected; }
    const GpuMesh* ghost() const { return m_ghost.empty() ? nullptr : &m_ghost; }
    // Changes whenever either mesh does.
    std::uint64_t version() const { return m_version; }

private:
    std::shared_ptr<const TriMesh> m_selectedSource;
    GpuMesh m_selected;
    std::shared_ptr<const Surface> m_ghostSurface;
    std::optional<MirrorPlane> m_ghostPlane;
    GpuMesh m_ghost;
    std::uint64_t m_version = 0;
};

} // namespace platefit
