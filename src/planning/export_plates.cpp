// Exporting plates: build what is not built (on every hardware thread), then
// one STL of all the shells (streamed one after another) or one file per plate.
#include "planning/export_plates.h"

#include "geometry/file_io.h"
#include "geometry/parallel_shares.h"
#include "geometry/volume.h"
#include "planning/plate_pipeline.h"

namespace platefit {

std::string PlateExportFailure::describe() const
{
    return "plate " + std::to_string(number) + " (" + article + "): " + problem;
}

std::filesystem::path separatePlatePath(const std::filesystem::path& out, std::size_t number,
                                        const std::string& article)
{
    const std::string extension = out.has_extension() ? out.extension().string() : ".stl";
    std::filesystem::path path = out;
    path.replace_filename(out.stem().string() + "_" + std::to_string(number) + "_" + article + extension);
    return path;
}

std::vector<std::filesystem::path> exportPaths(const std::vector<ExportPlate>& plates,
                                               const ExportOptions& options)
{
    if (!options.separate) {
        return {options.out};
    }
    std::vector<std::filesystem::path> paths;
    for (std::size_t i = 0; i < plates.size(); ++i) {
        paths.push_back(separatePlatePath(options.out, i + 1, plates[i].planned.article));
    }
    return paths;
}

Status checkNotBone(const std::vector<std::filesystem::path>& outputs, const SurfaceSource& bone)
{
    const auto files = isVolumePath(bone.path) ? volumeFiles(bone.path)
                                               : Expected(std::vector<std::filesystem::path>{bone.path});
    if (!files) {
        return Done{}; // the bone was read, so its files are there; nothing to compare when they are not
    }
    for (const std::filesystem::path& out : outputs) {
        for (const std::filesystem::path& file : *files) {
            std::error_code ec;
            if (std::filesystem::equivalent(out, file, ec)) {
                const std::string what =
                    isVolumePath(bone.path)
                        ? quotedPath(file) + ", a file of the bone volume " + quotedPath(bone.path)
                        : "the bone surface " + quotedPath(bone.path);
                return fail("cannot write " + quotedPath(out) + ": it is " + what +
                            " the plates are placed on; choose another output file");
            }
        }
    }
    return Done{};
}

std::vector<BuiltPlate> buildPlates(const Surface& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates,
                                    const std::vector<FractureLine>& fractures, PlateParts parts)
{
    const PlateRequest request{
        .buildShell = true, .fractures = &fractures, .measureFit = parts == PlateParts::ShellAndFit};
    std::vector<std::shared_ptr<const PlateGeometry>> geometries(plates.size());
    for (std::size_t i = 0; i < plates.size(); ++i) {
        geometries[i] = plates[i].built;
    }
    // The plates still to build are independent (the bone is read-only and
    // thread-safe): each share of threads takes every shares-th of them.
    constexpr std::size_t kMinPlatesPerThread = 4;
    const std::size_t shares = sharesFor(plates.size(), kMinPlatesPerThread);
    runShares(shares, [&](std::size_t share) {
        for (std::size_t i = share; i < plates.size(); i += shares) {
            if (!geometries[i]) {
                geometries[i] = std::make_shared<const PlateGeometry>(
                    computePlate(bone, catalog, plates[i].planned, request));
            }
        }
    });
    std::vector<BuiltPlate> built;
    built.reserve(plates.size());
    for (std::size_t i = 0; i < plates.size(); ++i) {
        built.push_back({i + 1, plates[i].planned, std::move(geometries[i])});
    }
    return built;
}

std::vector<PlateExportFailure> failedPlates(const std::vector<BuiltPlate>& plates)
{
    std::vector<PlateExportFailure> failed;
    for (const BuiltPlate& plate : plates) {
        if (!plate.ok()) {
            failed.push_back({plate.number, plate.planned.article, plate.geometry->problem});
        }
    }
    return failed;
}

Expected<ExportResult> writePlates(const std::vector<BuiltPlate>& plates, const ExportOptions& options)
{
    ExportResult result;
    result.failed = failedPlates(plates);
    std::vector<const BuiltPlate*> written;
    for (const BuiltPlate& plate : plates) {
        if (plate.ok()) {
            written.push_back(&plate);
        }
    }
    if (written.empty()) {
        return result;
    }
    if (options.separate) {
        for (const BuiltPlate* plate : written) {
            const TriMesh& shell = plate->geometry->implant->shell;
            const auto path = separatePlatePath(options.out, plate->number, plate->planned.article);
            if (Status status = writeStl(path, shell, options.format); !status) {
                return Error{status.error()};
            }
            result.written.push_back(path);
            result.triangles += shell.triangles.size();
        }
        result.platesWritten = written.size();
        return result;
    }
    std::vector<const TriMesh*> shells;
    for (const BuiltPlate* plate : written) {
        shells.push_back(&plate->geometry->implant->shell);
        result.triangles += plate->geometry->implant->shell.triangles.size();
    }
    if (Status status = writeStl(options.out, shells, options.format); !status) {
        return Error{status.error()};
    }
    result.written.push_back(options.out);
    result.platesWritten = written.size();
    return result;
}

Expected<ExportResult> exportPlates(const Bone& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates, const ExportOptions& options,
                                    const std::vector<FractureLine>& fractures)
{
    if (Status checked = checkNotBone(exportPaths(plates, options), bone.source); !checked) {
        return Error{checked.error()};
    }
    return writePlates(buildPlates(*bone.surface, catalog, plates, fractures), options);
}

std::optional<std::string> boneChangedWarning(const Plan& plan, const Bone& bone)
{
    if (plan.meshHash.empty() || bone.hash.empty() || plan.meshHash == bone.hash) {
        return std::nullopt;
    }
    return "'" + plan.meshPath.string() + "' has changed since the plan was saved (its hash differs)";
}

} // namespace platefit
