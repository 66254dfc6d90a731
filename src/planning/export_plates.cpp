// Exporting plates: build what is not built, then one combined STL (its
// triangles reserved once) or one file per plate.
#include "planning/export_plates.h"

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

std::vector<BuiltPlate> buildPlates(const Surface& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates)
{
    std::vector<BuiltPlate> built;
    built.reserve(plates.size());
    for (std::size_t i = 0; i < plates.size(); ++i) {
        const ExportPlate& plate = plates[i];
        std::shared_ptr<const PlateGeometry> geometry = plate.built;
        if (!geometry) {
            geometry =
                std::make_shared<const PlateGeometry>(computePlate(bone, catalog, plate.planned, true));
        }
        built.push_back({i + 1, plate.planned, std::move(geometry)});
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
    TriMesh combined;
    std::size_t positions = 0;
    for (const BuiltPlate* plate : written) {
        positions += plate->geometry->implant->shell.positions.size();
        result.triangles += plate->geometry->implant->shell.triangles.size();
    }
    combined.positions.reserve(positions);
    combined.triangles.reserve(result.triangles);
    for (const BuiltPlate* plate : written) {
        appendMesh(combined, plate->geometry->implant->shell);
    }
    if (Status status = writeStl(options.out, combined, options.format); !status) {
        return Error{status.error()};
    }
    result.written.push_back(options.out);
    result.platesWritten = written.size();
    return result;
}

Expected<ExportResult> exportPlates(const Surface& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates, const ExportOptions& options)
{
    return writePlates(buildPlates(bone, catalog, plates), options);
}

std::optional<std::string> boneChangedWarning(const Plan& plan, const Bone& bone)
{
    if (plan.meshHash.empty() || bone.hash.empty() || plan.meshHash == bone.hash) {
        return std::nullopt;
    }
    return "'" + plan.meshPath.string() + "' has changed since the plan was saved (its hash differs)";
}

} // namespace platefit
