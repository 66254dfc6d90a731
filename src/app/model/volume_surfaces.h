// Surfaces of a CT volume at a threshold, built on a worker thread of their own
// so the window never waits for marching cubes: a quick preview at voxel step 2
// first, then the full resolution. Only the latest request's surfaces come out;
// whatever an older request produces is dropped.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/model/revision_worker.h"
#include "planning/bone/bone.h"

namespace platefit {

struct SurfaceJob {
    BoneVolume volume;    // its voxels shared read-only with the UI thread
    SurfaceSource source; // names the volume's file, the threshold, step and pieces
};

Expected<Bone> buildSurfaceJob(const SurfaceJob& job);

class VolumeSurfaces {
public:
    static constexpr int previewStep = 2;

    VolumeSurfaces();

    // Starts building the surface of volume at iso, otherwise as source says (its
    // path, scale, pieces and step): the preview at previewStep times that step, then the full one.
    void request(BoneVolume volume, SurfaceSource source, float iso);
    // Drops whatever the outstanding request would still produce.
    void cancel();

    struct Update {
        bool full = false; // false: the step-2 preview
        Expected<Bone> bone;
    };
    // The latest request's surfaces finished since the last call, preview first.
    std::vector<Update> poll();

    // The threshold whose full surface is still to come.
    std::optional<float> pendingIso() const { return m_pendingIso; }
    // True while the worker runs or has jobs queued (stale ones included).
    bool busy() const { return m_worker.busy(); }
    void waitIdle() { m_worker.waitIdle(); }

private:
    enum Key { Preview, Full };
    RevisionWorker<SurfaceJob, Expected<Bone>> m_worker;
    std::uint64_t m_revision = 0;
    std::optional<float> m_pendingIso;
};

} // namespace platefit
