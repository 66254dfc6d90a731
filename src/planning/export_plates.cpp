// Exporting plates: build what is not built, then one combined STL (its
// triangles reserved once) or one file per plate.
#include "planning/export_plates.h"

#include "geometry/file_io.h"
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

namespace {

struct BuiltPlate {
    std::size_t number = 0;
    std::string article;
    std::shared_ptr<const Implant> implant;
};

// Refuses an output that is one of the files the bone is read from (the same
// file by another name, a link, a relative path, included).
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

} // namespace

Expected<ExportResult> exportPlates(const Bone& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates, const ExportOptions& options)
{
    std::vector<std::filesystem::path> outputs;
    for (std::size_t i = 0; i < plates.size() && options.separate; ++i) {
        outputs.push_back(separatePlatePath(options.out, i + 1, plates[i].planned.article));
    }
    if (!options.separate) {
        outputs.push_back(options.out);
    }
    if (Status checked = checkNotBone(outputs, bone.source); !checked) {
        return Error{checked.error()};
    }
    ExportResult result;
    std::vector<BuiltPlate> built;
    for (std::size_t i = 0; i < plates.size(); ++i) {
        const ExportPlate& plate = plates[i];
        std::shared_ptr<const Implant> implant = plate.built;
        if (!implant) {
            PlateGeometry geometry = computePlate(*bone.surface, catalog, plate.planned, true);
            if (!geometry.implant) {
                result.failed.push_back({i + 1, plate.planned.article, geometry.problem});
                continue;
            }
            implant = std::make_shared<const Implant>(std::move(*geometry.implant));
        }
        built.push_back({i + 1, plate.planned.article, std::move(implant)});
    }
    if (built.empty()) {
        return result;
    }
    if (options.separate) {
        for (const BuiltPlate& plate : built) {
            const auto path = separatePlatePath(options.out, plate.number, plate.article);
            if (Status written = writeStl(path, plate.implant->shell, options.format); !written) {
                return Error{written.error()};
            }
            result.written.push_back(path);
            result.triangles += plate.implant->shell.triangles.size();
        }
        result.platesWritten = built.size();
        return result;
    }
    TriMesh combined;
    std::size_t positions = 0;
    for (const BuiltPlate& plate : built) {
        positions += plate.implant->shell.positions.size();
        result.triangles += plate.implant->shell.triangles.size();
    }
    combined.positions.reserve(positions);
    combined.triangles.reserve(result.triangles);
    for (const BuiltPlate& plate : built) {
        appendMesh(combined, plate.implant->shell);
    }
    if (Status written = writeStl(options.out, combined, options.format); !written) {
        return Error{written.error()};
    }
    result.written.push_back(options.out);
    result.platesWritten = built.size();
    return result;
}

std::optional<std::string> boneChangedWarning(const Plan& plan, const Bone& bone)
{
    if (plan.meshHash.empty() || bone.hash.empty() || plan.meshHash == bone.hash) {
        return std::nullopt;
    }
    return "'" + plan.meshPath.string() + "' has changed since the plan was saved (its hash differs)";
}

} // namespace platefit
