// The one way plates leave platefit: the plates of a plan built on its bone and
// written as STL, all in one file or one file per plate, named one way; and the
// check that the bone has not changed since the plan was saved. The CLI's
// export, the viewer's and the report all use it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh_io.h"
#include "planning/bone.h"
#include "planning/catalog.h"
#include "planning/implant.h"
#include "planning/plan.h"

namespace platefit {

struct ExportPlate {
    PlannedPlate planned;
    // A shell already built for exactly this plate (the viewer's worker), or
    // null: it is built here.
    std::shared_ptr<const Implant> built;
};

struct ExportOptions {
    std::filesystem::path out;
    bool separate = false; // one file per plate, named by separatePlatePath
    StlFormat format = StlFormat::Binary;
};

// A plate that could not be built; number counts from 1 in plan order.
struct PlateExportFailure {
    std::size_t number = 0;
    std::string article;
    std::string problem;

    std::string describe() const; // "plate 2 (M-4322): surface ends ..."
};

struct ExportResult {
    std::vector<std::filesystem::path> written;
    std::size_t platesWritten = 0;
    std::size_t triangles = 0;
    std::vector<PlateExportFailure> failed; // left out; the others are still written
};

// The file of plate `number` (from 1) when each plate has its own:
// PLATES.stl gives PLATES_1_M-4322.stl (the extension of out, .stl when it has none).
std::filesystem::path separatePlatePath(const std::filesystem::path& out, std::size_t number,
                                        const std::string& article);

// Builds every plate that is not built yet on the bone and writes those that
// could be built. Fails when a file cannot be written, and before anything is
// built or written when a file it would write is one the bone is read from
// (its surface file, or any file of its volume): that would replace the
// patient's bone with plates.
Expected<ExportResult> exportPlates(const Bone& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates, const ExportOptions& options);

// "'x.stl' has changed since the plan was saved (its hash differs)" when the
// bone read now is not what the plan was placed on; empty when it is, or when
// either hash is unknown.
std::optional<std::string> boneChangedWarning(const Plan& plan, const Bone& bone);

} // namespace platefit
