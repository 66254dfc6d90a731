// The viewer's surface files loaded on a worker (see mesh_loader.h).
#include "app/model/mesh_loader.h"

#include <exception>
#include <new>

#include "core/file_io.h"
#include "core/thread_priority.h"

namespace platefit {

Expected<Bone> loadMeshJob(const SurfaceSource& source, Progress& progress)
{
    lowerThreadPriority(); // the window's frames first
    try {
        return loadBone(source, &progress);
    } catch (const std::bad_alloc&) {
        return fail("not enough memory to open " + quotedPath(source.path));
    } catch (const std::exception& error) {
        return fail("could not open " + quotedPath(source.path) + ": " + error.what());
    }
}

} // namespace platefit
