// The volume surface worker: a job per stage, the full mesh's once the preview
// is built, the BVH's (with the full mesh) once that is shown; results are matched by revision, and
// an older request's running job is stopped through its progress's cancel.
#include "app/model/volume_surfaces.h"

#include <utility>

#include "core/thread_priority.h"

namespace platefit {

Expected<SurfaceBuilt> buildSurfaceJob(const SurfaceJob& job)
{
    lowerThreadPriority(); // the window's frames first (the isosurface's threads inherit it)
    if (job.progress && job.progress->cancelled()) {
        return fail("the surface of '" + job.source.path.string() + "' was cancelled");
    }
    if (job.extracted) {
        reportProgress(job.progress.get(), "building the picking structure", 0.0);
        auto bone = boneFromVolumeMesh(job.volume, *job.extracted, job.source);
        if (!bone) {
            return Error{bone.error()};
        }
        return SurfaceBuilt{job.extracted, std::move(*bone)};
    }
    auto mesh = volumeSurfaceMesh(job.volume, job.source, job.progress.get());
    if (!mesh) {
        return Error{mesh.error()};
    }
    return SurfaceBuilt{std::make_shared<const VolumeMesh>(std::move(*mesh)), std::nullopt};
}

VolumeSurfaces::VolumeSurfaces(std::function<void()> finished)
    : m_worker(buildSurfaceJob, std::move(finished))
{
}

void VolumeSurfaces::request(BoneVolume volume, SurfaceSource source, float iso)
{
    cancel();
    m_pendingIso = iso;
    source.iso = iso;
    SurfaceJob job{std::move(volume), source, std::make_shared<TaskProgress>(), nullptr};
    job.source.step = source.step * previewStep;
    m_worker.submit(Preview, m_revision, job);
    job.source.step = source.step;
    m_request = std::move(job);
}

void VolumeSurfaces::cancel()
{
    ++m_revision;
    if (m_request) {
        m_request->progress->cancel();
    }
    m_request.reset();
    m_bvhWaits = false;
    m_pendingIso.reset();
}

std::optional<TaskProgress::Reading> VolumeSurfaces::progress() const
{
    if (!m_request) {
        return std::nullopt;
    }
    return m_request->progress->read();
}

bool VolumeSurfaces::shown()
{
    if (!m_bvhWaits || !m_request) {
        return false;
    }
    m_worker.submit(Bvh, m_revision, *m_request);
    m_bvhWaits = false;
    return true;
}

void VolumeSurfaces::waitIdle()
{
    do {
        m_worker.waitIdle();
        collect();
    } while (m_worker.busy() || shown()); // collecting the preview starts the full mesh
}

std::vector<VolumeSurfaces::Update> VolumeSurfaces::poll()
{
    collect();
    return std::exchange(m_collected, {});
}

void VolumeSurfaces::collect()
{
    for (auto& done : m_worker.poll()) {
        if (done.revision != m_revision || !m_request) {
            continue;
        }
        const Stage stage = done.key == Preview    ? Stage::Preview
                            : done.key == FullMesh ? Stage::FullMesh
                                                   : Stage::Full;
        Update update{stage, Done{}, nullptr, std::nullopt};
        if (!done.result) {
            update.status = Error{done.result.error()};
        } else {
            update.mesh = done.result->mesh->mesh;
            update.bone = std::move(done.result->bone);
        }
        if (stage == Stage::Preview) {
            // At once, while the preview is drawn: the window's frame runs at a
            // higher priority than this worker (a failed preview may still have a full surface).
            m_worker.submit(FullMesh, m_revision, *m_request);
        } else if (stage == Stage::FullMesh && update.status) {
            m_request->extracted = done.result->mesh;
            m_bvhWaits = true;
        } else {
            m_request.reset(); // the bone, or the full surface's failure: the request is done
            m_pendingIso.reset();
        }
        m_collected.push_back(std::move(update));
    }
}

} // namespace platefit
