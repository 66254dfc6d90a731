// The bone's GPU meshes and their preparation (see bone_view.h).
#include "app/window/detail/bone_view.h"

#include <utility>

#include "core/thread_priority.h"

namespace platefit {

BoneView::BoneView()
    : m_worker([](const std::shared_ptr<const TriMesh>& mesh) {
          lowerThreadPriority(); // the window's frames first
          return prepareBoneDisplay(*mesh);
      })
{
}

Status BoneView::show(std::shared_ptr<const TriMesh> mesh, Prepare prepare, Faces asIs)
{
    if (mesh == m_shown && mesh) {
        return Done{};
    }
    ++m_requested;
    m_shown = mesh;
    m_bounds = boundingBox(*mesh);
    if (mesh->triangles.size() <= proxyTriangleLimit) {
        // Small: tens of milliseconds here, and the view is never a frame behind.
        return upload(prepareBoneDisplay(*mesh));
    }
    ++m_version;
    m_proxy = GpuMesh();
    Status uploaded = m_full.upload(*mesh, asIs);
    if (uploaded && prepare == Prepare::Later) {
        m_worker.submit(0, m_requested, std::move(mesh));
    }
    return uploaded;
}

void BoneView::clear()
{
    ++m_requested; // a mesh still being prepared is not shown
    m_shown.reset();
    m_full = GpuMesh();
    m_proxy = GpuMesh();
    m_bounds.reset();
    ++m_version;
}

Status BoneView::poll()
{
    Status status = Done{};
    for (auto& done : m_worker.poll()) {
        if (done.revision == m_requested) {
            status = upload(done.result);
        }
    }
    return status;
}

Status BoneView::upload(const BoneDisplay& display)
{
    ++m_version;
    m_proxy = GpuMesh();
    if (Status s = m_full.upload(display.full, display.faces); !s) {
        return s;
    }
    if (display.proxy) {
        return m_proxy.upload(*display.proxy, display.proxyFaces);
    }
    return Done{};
}

const GpuMesh* BoneView::forFrame(bool moving) const
{
    if (moving && !m_proxy.empty()) {
        return &m_proxy;
    }
    return m_full.empty() ? nullptr : &m_full;
}

} // namespace platefit
