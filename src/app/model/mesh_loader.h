// A surface file (STL, OBJ) opened for the viewer on a worker thread of its
// own (MeshLoader), so that the window keeps drawing, with the status line's
// bar, while a large mesh is read, cleaned and its BVH built; the plan open
// stays until the new bone is ready.
#pragma once

#include "app/model/latest_task.h"
#include "planning/bone/bone.h"

namespace platefit {

// The bone of the file source names (loadBone; progress hears "loading"), or
// why it cannot be one, naming the file. Never throws: a file too large for
// the memory there is, or any other failure, fails like any bad file.
Expected<Bone> loadMeshJob(const SurfaceSource& source, Progress& progress);

using MeshLoader = LatestTask<SurfaceSource, Expected<Bone>>;

} // namespace platefit
