// The bone as the 3D view draws it: the full mesh in vertex-cache order, and for
// a large bone a proxy of at most 150 k triangles drawn while the view moves.
// Preparing them (meshoptimizer, the shell check that allows back-face culling)
// is done at once for a small bone and on a worker of its own for a large one;
// until then the view draws the large mesh as it is (both sides, in its own
// order: slower to draw, but on screen at once). Picking and planning never see this.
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

    // Whether a large mesh is prepared for drawing: Never for one soon replaced (a preview).
    enum class Prepare { Later, Never };
    // Shows this mesh from now on; a large one as it is until the worker has
    // prepared it, its faces drawn as asIs says (a volume's isosurface is closed
    // and outward by construction; a file's is not known until it is checked).
    // The mesh shown already is left as it is. Fails when the GPU cannot take it.
    Status show(std::shared_ptr<const TriMesh> mesh, Prepare prepare = Prepare::Later,
                Faces asIs = Faces::TwoSided);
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
    std::shared_ptr<const TriMesh> m_shown; // the mesh last shown
    GpuMesh m_full;
    GpuMesh m_proxy;
    std::optional<Box> m_bounds;
    std::uint64_t m_version = 0;   // of what the GPU meshes hold
    std::uint64_t m_requested = 0; // of the last mesh shown
};

} // namespace platefit
