// The one way plates leave platefit: the plates of a plan built on its bone
// (each once: its shell and fit, for the STL, the JSON report and the report's
// pictures alike) and written as STL, all in one file or one file per plate,
// named one way, never over a file of the bone; and the check that the bone has
// not changed since the plan was saved. The CLI's export, the viewer's and the
// report all use it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/progress.h"
#include "mesh/mesh_io.h"
#include "planning/bone/bone.h"
#include "planning/catalog/catalog.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan.h"
#include "planning/plate/implant.h"

namespace platefit {

struct ExportPlate {
    PlannedPlate planned;
    // The plate already built for exactly this plan entry (the viewer's worker:
    // its shell and fit), or null: it is built here.
    std::shared_ptr<const PlateGeometry> built;
};

// A plate of the plan as it was built: its number from 1 in plan order and its
// geometry (never null), with the implant and fit or, when it could not be
// built, the problem.
struct BuiltPlate {
    std::size_t number = 0;
    PlannedPlate planned;
    std::shared_ptr<const PlateGeometry> geometry;

    bool ok() const { return geometry->implant.has_value(); }
};

struct ExportOptions {
    std::filesystem::path out;
    bool separate = false; // one file per plate, named by separatePlatePath
    StlFormat format = StlFormat::Binary;
};

// A plate that could not be built; number counts from 1 in plan order.
struct PlateExportFailure {
    std::size_t number = 0;
    std::string id;
    std::string problem;

    std::string describe() const; // "plate 2 (M-4322): surface ends ..."
};

struct ExportResult {
    std::vector<std::filesystem::path> written;
    std::size_t platesWritten = 0;
    std::size_t triangles = 0;
    std::vector<PlateExportFailure> failed; // left out; the others are still written
};

// out with suffix added to its stem: PLATES.stl and "_1" give PLATES_1.stl
// (the extension of out, .stl when it has none).
std::filesystem::path suffixedPath(const std::filesystem::path& out, const std::string& suffix);

// The file of plate `number` (from 1) when each plate has its own:
// PLATES.stl gives PLATES_1_M-4322.stl (the extension of out, .stl when it has none).
std::filesystem::path separatePlatePath(const std::filesystem::path& out, std::size_t number,
                                        const std::string& article);

// The files an export writes: options.out, or one file per plate (separatePlatePath).
std::vector<std::filesystem::path> exportPaths(const std::vector<ExportPlate>& plates,
                                               const ExportOptions& options);

// Refuses to write any of outputs when it is one of the files the bone is read
// from (its surface file, or any file of its volume; the same file by another
// name, a link or a relative path included): that would replace the patient's
// bone with plates. Checked before anything is built or written.
Status checkNotBone(const std::vector<std::filesystem::path>& outputs, const SurfaceSource& bone);

// What buildPlates makes of the plates still to build.
enum class PlateParts {
    ShellAndFit, // for a report of the fit
    ShellOnly,   // for the STL alone
};

// Every plate in plan order: those already built as they are, the others built
// here (the shell and, unless only it is asked for, the fit; a plate across
// one of the plan's lines, traced by traceFractures, with its holes counted on
// each side of it; on a bone of several fragments, fragmentOf's numbers by
// triangle, with its screws counted in each). progress, when given, hears
// "plates" and the fraction taken, as buildPlatesInOrder reports it.
std::vector<BuiltPlate>
buildPlates(const Surface& bone, const Catalog& catalog, const std::vector<ExportPlate>& plates,
            const std::vector<FractureLine>& fractures = {}, PlateParts parts = PlateParts::ShellAndFit,
            std::span<const std::uint32_t> fragmentOf = {}, Progress* progress = nullptr);

// The plates as buildPlates makes them, each handed to take in plan order as
// soon as it and those before it are built, while the later ones are built on
// every hardware thread (at most a few per thread ahead of take, so a plan of
// any length holds a few plates in memory, not all). Returns take's first
// failure, and then builds no more. An exception thrown by take or by a build
// is thrown here once every thread has stopped. progress, when given, hears
// "plates" and the fraction of them taken before each take, and 1 at the end
// (also when take failed), on this thread.
Status buildPlatesInOrder(const Surface& bone, const Catalog& catalog, const std::vector<ExportPlate>& plates,
                          const std::vector<FractureLine>& fractures, PlateParts parts,
                          const std::function<Status(BuiltPlate&&)>& take,
                          std::span<const std::uint32_t> fragmentOf = {}, Progress* progress = nullptr);

// The plates that could not be built, in plan order.
std::vector<PlateExportFailure> failedPlates(const std::vector<BuiltPlate>& plates);

// Writes plates as they are added: into one STL, made with the first plate that
// could be built and written whole by finish(), or each into a file of its own.
// Those that could not be built are listed in the result's failed; when none
// could, no file is written.
class PlatesWriter {
public:
    explicit PlatesWriter(ExportOptions options) : m_options(std::move(options)) {}

    // Fails only when a file cannot be written.
    Status add(const BuiltPlate& plate);
    Expected<ExportResult> finish();

private:
    ExportOptions m_options;
    std::optional<StlFileWriter> m_combined;
    ExportResult m_result;
};

// checkNotBone on exportPaths, then buildPlatesInOrder into a PlatesWriter:
// each plate is written while the next ones are built (progress as there).
Expected<ExportResult> exportPlates(const Bone& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates, const ExportOptions& options,
                                    const std::vector<FractureLine>& fractures = {},
                                    Progress* progress = nullptr);

// "'x.stl' has changed since the plan was saved (its hash differs)" when the
// bone read now is not what the plan was placed on; empty when it is, or when
// either hash is unknown.
std::optional<std::string> boneChangedWarning(const Plan& plan, const Bone& bone);

} // namespace platefit
