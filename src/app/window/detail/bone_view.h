// The bone as the 3D view draws it: the full mesh in vertex-cache order, and for
// a large bone a proxy of at most 150 k triangles drawn while the view moves.
// Preparing them (meshoptimizer, the shell check that allows back-face culling)
// is done at once for a small bone and on a worker of its own for a large one;
// until then the view keeps what it showed. Picking and planning never see this.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "app/model/revision_worker.h"
#include "core/expected.h"
#include "render/display_mesh.h"
#include "render/gpu_mesh.h"

namespace platefit {

class BoneView {
public:
    BoneView();

    // Shows this mesh from now on (once prepared; a large one on the worker).
    // Fails when the GPU cannot take a small one.
    Status show(std::shared_ptr<const TriMesh> mesh);
    void clear();
    // Uploads what the worker has finished; fails when the GPU cannot take it.
    Status poll();

    // What to draw this frame: the proxy while the view moves, when there is one.
    const GpuMesh* forFrame(bool moving) const;
    // Changes whenever what forFrame gives changes (0: nothing to draw).
    std::uint64_t version() const { return m_full.empty() ? 0 : m_version; }
    // The bounds of the mesh last shown, prepared or not (to frame the camera).
    const std::optional<Box>& bounds() const { return m_bounds; }
    bool preparing() const { return m_worker.busy(); }
    void waitIdle() { m_worker.waitIdle(); }

private:
    Status upload(const BoneDisplay& display);

    RevisionWorker<std::shared_ptr<const TriMesh>, BoneDisplay> m_worker;
    GpuMesh m_full;
    GpuMesh m_proxy;
    std::optional<Box> m_bounds;
    std::uint64_t m_version = 0;   // of what the GPU meshes hold
    std::uint64_t m_requested = 0; // of the last mesh shown
};

} // namespace platefit
