// Opening a bone surface: pick the reader by extension, then clean the raw
// triangles into a welded mesh with normals, and tell the user what was done.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/file_formats.h"
#include "core/file_io.h"
#include "core/number_text.h"
#include "core/text_case.h"
#include "mesh/mesh_io.h"

namespace platefit {

namespace {

// Bone surfaces are between a child's orbit and a whole skeleton: outside this
// range the file is most likely in other units.
constexpr float kMinPlausibleDiagonal = 20.0f;
constexpr float kMaxPlausibleDiagonal = 2000.0f;

// The warning, and the scale to mm of the unit the size most likely is in.
void noteImplausibleSize(const std::filesystem::path& path, float diagonal, LoadReport& report)
{
    struct Unit {
        const char* name;
        float toMm;
    };
    static constexpr Unit kUnits[] = {
        {"cm", 10.0f}, {"inches", 25.4f}, {"m", 1000.0f}, {"0.1 mm", 0.1f}, {"um", 0.001f}};
    std::string warning = quotedPath(path) + " is " + numberText(diagonal, 4) +
                          " mm across (bounding-box diagonal), " +
                          (diagonal < kMinPlausibleDiagonal ? "small" : "large") + " for a bone in mm";
    report.implausibleSize = true;
    for (const Unit& unit : kUnits) {
        const float scaled = diagonal * unit.toMm;
        if (scaled >= kMinPlausibleDiagonal && scaled <= kMaxPlausibleDiagonal) {
            report.likelyScale = unit.toMm;
            warning +=
                std::string("; it may be in ") + unit.name + " (x" + numberText(unit.toMm, 4) + " to mm)";
            break;
        }
    }
    report.warnings.push_back(warning);
}

// The file's triangles, welded, with normals; filePositions is how many
// positions the file has (an STL repeats each corner).
Expected<WeldedMesh> readWelded(const std::filesystem::path& path, bool stl, std::size_t& nonFinite,
                                std::size_t& filePositions, Progress* progress)
{
    if (stl) {
        Expected<WeldedMesh> read = readStlWelded(path, &nonFinite, progress);
        if (read) {
            filePositions = 3 * read->mesh.triangles.size();
        }
        return read;
    }
    Expected<TriMesh> obj = readObj(path, &nonFinite);
    if (!obj) {
        return Error{obj.error()};
    }
    filePositions = obj->positions.size();
    return weld(*obj);
}

} // namespace

Status checkBoneSurface(const std::filesystem::path& path, float scale, LoadedMesh& loaded,
                        std::optional<MeshExtent> extent)
{
    LoadReport& report = loaded.report;
    if (!extent) {
        extent = MeshExtent{boundingBox(loaded.mesh)};
    }
    report.degenerateRemoved = removeDegenerateTriangles(loaded.mesh, *extent);
    if (loaded.mesh.empty()) {
        return fail(cannotRead(path) + "no usable triangles: all " + std::to_string(report.trianglesRead) +
                    " are degenerate (zero area)" +
                    (report.nonFiniteDropped > 0 ? " or have NaN or infinite coordinates" : ""));
    }
    if (report.degenerateRemoved > 0) {
        extent->bounds = boundingBox(loaded.mesh); // a removed needle may have reached farther
    }
    const float diagonal = extent->bounds.diagonal() * scale;
    if (diagonal < kMinPlausibleDiagonal || diagonal > kMaxPlausibleDiagonal) {
        noteImplausibleSize(path, diagonal, report);
    }
    return Done{};
}

Expected<LoadedMesh> loadMesh(const std::filesystem::path& path, const LoadOptions& options)
{
    const std::string prefix = cannotRead(path);
    if (!std::isfinite(options.scale) || options.scale <= 0.0f) {
        return fail(prefix + "the scale " + numberText(options.scale, 4) + " is not a positive number");
    }
    const FileFormat* format = formatOfName(path);
    if (format == nullptr || format->kind != FileKind::Mesh) {
        return fail(prefix + "unknown file type '" + lowercase(path.extension().string()) + "' (expected " +
                    endingsOf(FileKind::Mesh, ", ", " or ") + ")");
    }
    std::size_t nonFinite = 0;
    std::size_t filePositions = 0;
    reportProgress(options.progress, "loading", 0.0);
    Expected<WeldedMesh> read =
        readWelded(path, format->id == FileFormatId::Stl, nonFinite, filePositions, options.progress);
    reportProgress(options.progress, "loading", 0.7); // read and welded: the clean-up is left
    if (!read) {
        return fail(read.error());
    }
    LoadedMesh loaded{std::move(read->mesh), {}};
    TriMesh& mesh = loaded.mesh;
    LoadReport& report = loaded.report;
    report.nonFiniteDropped = nonFinite;
    report.trianglesRead = mesh.triangles.size() + nonFinite;
    if (mesh.empty()) {
        if (nonFinite > 0) {
            return fail(prefix + "no usable triangles: all " + std::to_string(nonFinite) +
                        " have NaN or infinite coordinates");
        }
        return fail(prefix + "the file holds no triangles");
    }
    if (nonFinite > 0) {
        report.warnings.push_back(quotedPath(path) + ": dropped " + std::to_string(nonFinite) + " of " +
                                  std::to_string(report.trianglesRead) +
                                  " triangles with NaN or infinite coordinates");
    }
    if (Status checked = checkBoneSurface(path, options.scale, loaded, read->extent); !checked) {
        return fail(checked.error());
    }
    // Again once degenerate triangles are gone: it drops the vertices only
    // they used, and their share of the normals.
    if (report.degenerateRemoved > 0) {
        weldIdenticalPositions(mesh);
    }
    report.verticesWelded = filePositions - mesh.positions.size();
    if (options.scale != 1.0f) {
        scaleMesh(mesh, options.scale); // the normals keep their directions
    }
    reportProgress(options.progress, "loading", 1.0);
    return loaded;
}

} // namespace platefit
