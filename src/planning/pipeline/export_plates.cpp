// Exporting plates: one STL of all the shells (streamed one after another) or
// one file per plate, each plate written as it comes.
#include "planning/pipeline/export_plates.h"

#include "core/file_io.h"
#include "volume/volume.h"

namespace platefit {

std::string PlateExportFailure::describe() const
{
    return "plate " + std::to_string(number) + " (" + id + "): " + problem;
}

std::filesystem::path suffixedPath(const std::filesystem::path& out, const std::string& suffix)
{
    const std::string extension = out.has_extension() ? out.extension().string() : ".stl";
    std::filesystem::path path = out;
    path.replace_filename(out.stem().string() + suffix + extension);
    return path;
}

std::filesystem::path separatePlatePath(const std::filesystem::path& out, std::size_t number,
                                        const std::string& article)
{
    return suffixedPath(out, "_" + std::to_string(number) + "_" + article);
}

std::vector<std::filesystem::path> exportPaths(const std::vector<ExportPlate>& plates,
                                               const ExportOptions& options)
{
    if (!options.separate) {
        return {options.out};
    }
    std::vector<std::filesystem::path> paths;
    for (std::size_t i = 0; i < plates.size(); ++i) {
        paths.push_back(separatePlatePath(options.out, i + 1, plates[i].planned.id));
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

namespace {

PlateExportFailure failureOf(const BuiltPlate& plate)
{
    return {plate.number, plate.planned.id, plate.geometry->problem};
}

} // namespace

std::vector<PlateExportFailure> failedPlates(const std::vector<BuiltPlate>& plates)
{
    std::vector<PlateExportFailure> failed;
    for (const BuiltPlate& plate : plates) {
        if (!plate.ok()) {
            failed.push_back(failureOf(plate));
        }
    }
    return failed;
}

Status PlatesWriter::add(const BuiltPlate& plate)
{
    if (!plate.ok()) {
        m_result.failed.push_back(failureOf(plate));
        return Done{};
    }
    const TriMesh& shell = plate.geometry->implant->shell;
    if (m_options.separate) {
        const auto path = separatePlatePath(m_options.out, plate.number, plate.planned.id);
        if (Status status = writeStl(path, shell, m_options.format); !status) {
            return status;
        }
        m_result.written.push_back(path);
    } else {
        if (!m_combined) {
            Expected<StlFileWriter> file = StlFileWriter::create(m_options.out, m_options.format);
            if (!file) {
                return Error{file.error()};
            }
            m_combined.emplace(std::move(*file));
        }
        if (Status status = m_combined->add(shell); !status) {
            return status;
        }
    }
    m_result.triangles += shell.triangles.size();
    ++m_result.platesWritten;
    return Done{};
}

Expected<ExportResult> PlatesWriter::finish()
{
    if (m_combined) {
        Status committed = m_combined->commit();
        m_combined.reset();
        if (!committed) {
            return Error{committed.error()};
        }
        m_result.written.push_back(m_options.out);
    }
    return std::move(m_result);
}

Expected<ExportResult> exportPlates(const Bone& bone, const Catalog& catalog,
                                    const std::vector<ExportPlate>& plates, const ExportOptions& options,
                                    const std::vector<FractureLine>& fractures, Progress* progress)
{
    if (Status checked = checkNotBone(exportPaths(plates, options), bone.source); !checked) {
        return Error{checked.error()};
    }
    PlatesWriter writer(options);
    if (Status written = buildPlatesInOrder(
            *bone.surface, catalog, plates, fractures, PlateParts::ShellOnly,
            [&](BuiltPlate&& plate) { return writer.add(plate); }, {}, progress);
        !written) {
        return Error{written.error()};
    }
    return writer.finish();
}

std::optional<std::string> boneChangedWarning(const Plan& plan, const Bone& bone)
{
    if (plan.meshHash.empty() || bone.hash.empty() || plan.meshHash == bone.hash) {
        return std::nullopt;
    }
    return "'" + plan.meshPath.string() + "' has changed since the plan was saved (its hash differs)";
}

} // namespace platefit
