// The volume surface worker: jobs under two keys, so a new request replaces both
// a queued preview and a queued full build; results are matched by revision. A
// replaced job keeps its place in the queue, so a full build can come first.
#include "app/model/volume_surfaces.h"

namespace platefit {

Expected<Bone> buildSurfaceJob(const SurfaceJob& job) { return boneFromVolume(job.volume, job.source); }

VolumeSurfaces::VolumeSurfaces() : m_worker(buildSurfaceJob) {}

void VolumeSurfaces::request(BoneVolume volume, SurfaceSource source, float iso)
{
    ++m_revision;
    m_pendingIso = iso;
    source.iso = iso;
    SurfaceJob job{std::move(volume), source};
    job.source.step = source.step * previewStep;
    m_worker.submit(Preview, m_revision, job);
    job.source.step = source.step;
    m_worker.submit(Full, m_revision, std::move(job));
}

void VolumeSurfaces::cancel()
{
    ++m_revision;
    m_pendingIso.reset();
}

std::vector<VolumeSurfaces::Update> VolumeSurfaces::poll()
{
    std::vector<Update> updates;
    for (auto& done : m_worker.poll()) {
        if (done.revision != m_revision) {
            continue;
        }
        bool full = done.key == Full;
        if (!full && !m_pendingIso) {
            continue; // the queue can run a request's full build before its preview
        }
        if (full) {
            m_pendingIso.reset();
        }
        updates.push_back({full, std::move(done.result)});
    }
    return updates;
}

} // namespace platefit
