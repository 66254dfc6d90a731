// Surfaces of a CT volume at a threshold, built on a worker thread of their own
// so the window never waits for marching cubes: a quick preview at voxel step 2
// first, then the full resolution's mesh, shown at once, then its Surface (the
// BVH picks and plans need), which makes it the bone. The full mesh is built
// while the preview is drawn (the worker runs below the window's priority); the
// BVH starts once the full mesh is on screen (shown()), so that the frame
// drawing those millions of triangles has the cores. Only the latest request's surfaces come out; a
// newer request or a cancel stops the older one's work.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/model/revision_worker.h"
#include "app/model/task_progress.h"
#include "planning/bone/bone.h"

namespace platefit {

struct SurfaceJob {
    BoneVolume volume;                           // its voxels shared read-only with the UI thread
    SurfaceSource source;                        // names the volume's file, the threshold, step and pieces
    std::shared_ptr<TaskProgress> progress;      // the request's: how far, and its cancel
    std::shared_ptr<const VolumeMesh> extracted; // set: only the BVH over it is left to build
};

// What one job made: the isosurface's mesh, or (for a job with a mesh) the bone.
struct SurfaceBuilt {
    std::shared_ptr<const VolumeMesh> mesh;
    std::optional<Bone> bone;
};

Expected<SurfaceBuilt> buildSurfaceJob(const SurfaceJob& job);

class VolumeSurfaces {
public:
    static constexpr int previewStep = 2;

    // finished is called (on the worker's thread) whenever a stage is ready to poll.
    explicit VolumeSurfaces(std::function<void()> finished = {});

    // Starts building the surface of volume at iso, otherwise as source says (its
    // path, scale, pieces and step): the preview at previewStep times that step,
    // then the full one. The request before it is cancelled.
    void request(BoneVolume volume, SurfaceSource source, float iso);
    // Stops and drops whatever the outstanding request would still produce.
    void cancel();

    enum class Stage {
        Preview,  // the step-2 mesh: to show
        FullMesh, // the full mesh: to show while its BVH is built
        Full,     // the bone: the full mesh with its BVH
    };
    struct Update {
        Stage stage = Stage::Preview;
        Status status = Done{};              // an error names the file and the threshold
        std::shared_ptr<const TriMesh> mesh; // every stage's, when it succeeded
        std::optional<Bone> bone;            // Full's
    };
    // The latest request's stages finished since the last call, in order.
    std::vector<Update> poll();
    // What poll gave is on screen: the BVH's stage starts after the full mesh. True when it did.
    bool shown();

    // The threshold whose full surface is still to come.
    std::optional<float> pendingIso() const { return m_pendingIso; }
    // How far the outstanding request is (nothing when there is none).
    std::optional<TaskProgress::Reading> progress() const;
    // True while a request is outstanding, or the worker runs or has jobs queued (stale ones included).
    bool busy() const { return m_request.has_value() || m_worker.busy(); }
    // Blocks until the outstanding request is finished (for --frames and tests).
    void waitIdle();

private:
    enum Key { Preview, FullMesh, Bvh };
    // Takes the worker's results of the latest request into m_collected.
    void collect();

    std::vector<Update> m_collected;
    RevisionWorker<SurfaceJob, Expected<SurfaceBuilt>> m_worker;
    std::uint64_t m_revision = 0;
    std::optional<float> m_pendingIso;
    std::optional<SurfaceJob> m_request; // the outstanding request's full job
    bool m_bvhWaits = false;             // its full mesh is out: the BVH starts once it is shown
};

} // namespace platefit
