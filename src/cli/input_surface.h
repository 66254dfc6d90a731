// The one way every subcommand gets its bone surface: from --mesh/--scale (or a
// plan's mesh fields) to a loaded, welded mesh and its BVH. A new kind of input
// (a CT volume with a threshold) is added here and nowhere else.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "geometry/bone_source.h"
#include "geometry/mesh_io.h"
#include "planning/surface.h"

namespace platefit {

// The options of the surface source, to append to a subcommand's own.
std::vector<OptionSpec> withSurfaceOptions(std::vector<OptionSpec> options);
// --mesh (required), --scale, and for a CT volume --iso, --step, --all-pieces; errors are usage errors.
Expected<SurfaceSource> surfaceSourceFrom(const Arguments& arguments);

struct SurfaceMesh {
    LoadedMesh loaded;
    double loadMs = 0.0; // reading, cleaning, welding, normals
};

struct InputSurface {
    std::shared_ptr<const Surface> surface;
    LoadReport report;
    double loadMs = 0.0;
    double bvhMs = 0.0;
};

// Reads the mesh; the load report's warnings go to `warnings`. Errors name the file.
Expected<SurfaceMesh> loadSurfaceMesh(const SurfaceSource& source, std::ostream& warnings);
Expected<std::shared_ptr<const Surface>> buildSurface(TriMesh mesh);
// Both of the above.
Expected<InputSurface> loadInputSurface(const SurfaceSource& source, std::ostream& warnings);

} // namespace platefit
