// Reading the bone: surface files through the mesh loader, volumes through a
// volume reader and the isosurface, then the Surface (BVH) and the hash.
#include "planning/bone/bone.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <future>

#include "core/number_text.h"
#include "core/stopwatch.h"
#include "planning/bone/detail/bone_hash.h"
#include "volume/isosurface.h"

namespace platefit {

const char* spaceName(SurfaceSpace space) { return space == SurfaceSpace::Ras ? "RAS" : "LPS"; }

std::optional<SurfaceSpace> parseSpace(std::string_view name)
{
    if (name == "LPS") {
        return SurfaceSpace::Lps;
    }
    if (name == "RAS") {
        return SurfaceSpace::Ras;
    }
    return std::nullopt;
}

Expected<float> parseThreshold(std::string_view text)
{
    if (text == "bone") {
        return boneHu;
    }
    if (text == "dense-bone") {
        return denseBoneHu;
    }
    float value = 0.0f;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
        return fail("a bone threshold is a number, 'bone' (300 HU) or 'dense-bone' (700 HU), not '" +
                    std::string(text) + "'");
    }
    return value;
}

IsoRange isoRange(const Volume& volume)
{
    IsoRange range;
    if (volume.values.empty()) {
        return range;
    }
    const auto [lo, hi] = std::minmax_element(volume.values.begin(), volume.values.end());
    range.low = *lo;
    range.high = *hi;
    const bool hounsfield = range.low <= -500.0f && range.high >= 1000.0f;
    range.suggested = hounsfield ? boneHu : 0.5f * (range.low + range.high);
    return range;
}

Status checkSource(const SurfaceSource& source)
{
    if (!std::isfinite(source.scale) || !(source.scale > 0.0f)) {
        return fail("the scale of '" + source.path.string() + "' must be a positive number, not " +
                    numberText(source.scale));
    }
    if (!isVolumePath(source.path)) {
        return Done{};
    }
    if (!source.iso) {
        return fail("'" + source.path.string() + "' is a CT volume: it needs a bone threshold");
    }
    if (!std::isfinite(*source.iso)) {
        return fail("the bone threshold of '" + source.path.string() + "' must be a finite number");
    }
    if (source.step < 1) {
        return fail("the voxel step of '" + source.path.string() + "' must be 1 or more, not " +
                    std::to_string(source.step));
    }
    return Done{};
}

namespace {

// A threshold means nothing to a surface file: noted, and not kept with its bone.
SurfaceSource withoutThreshold(SurfaceSource source, LoadReport& report)
{
    if (source.iso) {
        report.warnings.push_back("'" + source.path.string() +
                                  "' is a surface, not a CT volume: the bone threshold is ignored");
        source.iso.reset();
    }
    return source;
}

// A surface file in the frame its source declares, brought to LPS: RAS is the
// half turn about the superior axis (x and y mirrored; winding and normals
// stay outward).
Expected<LoadedMesh> loadSurfaceFile(const SurfaceSource& source, Progress* progress)
{
    auto loaded = loadMesh(source.path, LoadOptions{source.scale, progress});
    if (!loaded || source.space == SurfaceSpace::Lps) {
        return loaded;
    }
    for (std::vector<glm::vec3>* vectors : {&loaded->mesh.positions, &loaded->mesh.normals}) {
        for (glm::vec3& v : *vectors) {
            v = {-v.x, -v.y, v.z};
        }
    }
    loaded->report.notes.push_back("orientation: declared RAS, mirrored in x and y to LPS");
    return loaded;
}

// What a volume's reader said about its orientation, into the load report: a
// frame it had to assume is worth a warning, one it converted a note.
void noteOrientation(const Volume& volume, const SurfaceSource& source, LoadReport& report)
{
    for (const std::string& note : volume.notes) {
        (volume.orientationAssumed ? report.warnings : report.notes).push_back(note);
    }
    for (const std::string& warning : volume.warnings) {
        report.warnings.push_back(warning);
    }
    if (source.space == SurfaceSpace::Ras) {
        report.warnings.push_back("'" + source.path.string() +
                                  "' is a CT volume: its orientation comes from its header, the RAS "
                                  "declaration is ignored");
    }
}

// The surface of a volume at source.iso, checked as a surface file is.
Expected<LoadedMesh> volumeMesh(const Volume& volume, const SurfaceSource& source, Progress* progress)
{
    if (Status checked = checkSource(source); !checked) {
        return Error{checked.error()};
    }
    Isosurface surface = extractIsosurface(volume, {*source.iso, source.step, !source.allPieces, 0, progress});
    if (surface.cancelled) {
        return fail("the surface of '" + source.path.string() + "' was cancelled");
    }
    if (surface.mesh.empty()) {
        const IsoRange range = isoRange(volume);
        return fail("'" + source.path.string() + "' has no surface at threshold " + numberText(*source.iso) +
                    " (its values run from " + numberText(range.low) + " to " + numberText(range.high) + ")");
    }
    LoadedMesh loaded;
    noteOrientation(volume, source, loaded.report);
    loaded.report.trianglesRead = surface.mesh.triangles.size();
    loaded.report.piecesDropped = surface.piecesDropped;
    if (surface.piecesDropped > 0) {
        loaded.report.warnings.push_back("kept the largest of " + std::to_string(surface.pieces) +
                                         " pieces of the surface");
    }
    loaded.mesh = std::move(surface.mesh);
    // A volume's header can give its spacing in other units than mm, as a surface file can.
    if (Status checked = checkBoneSurface(source.path, source.scale, loaded); !checked) {
        return Error{checked.error()};
    }
    if (source.scale != 1.0f) {
        scaleMesh(loaded.mesh, source.scale);
    }
    return loaded;
}

Expected<Bone> boneFromMesh(std::shared_ptr<const TriMesh> mesh, LoadReport report, const SurfaceSource& source,
                            double readMs)
{
    const Stopwatch clock;
    auto surface = Surface::build(std::move(mesh));
    if (!surface) {
        return fail("cannot use '" + source.path.string() + "': " + surface.error());
    }
    Bone bone;
    bone.source = source;
    bone.surface = std::move(*surface);
    bone.report = std::move(report);
    bone.readMs = readMs;
    bone.bvhMs = clock.elapsedMs();
    return bone;
}

// The bone's files hashed on a thread of their own while they are read and
// turned into a surface (on a 6.4 M-triangle STL the hash is a quarter of the
// reading); run when asked for instead when no thread can be started, and for a
// DICOM folder, whose files are listed by GDCM, which the reader uses too.
std::future<Expected<std::string>> hashWhileReading(const std::filesystem::path& path)
{
    std::error_code ec;
    const bool dicomFolder = std::filesystem::is_directory(path, ec);
    return std::async(dicomFolder ? std::launch::deferred : std::launch::async | std::launch::deferred,
                      hashBoneSource, path);
}

// The hash, or "" when the files could not be hashed: the bone is still worth
// planning on, and a plan saved on it just cannot tell later whether it changed.
std::string hashText(std::future<Expected<std::string>>& pending)
{
    const Expected<std::string> hash = pending.get();
    return hash ? *hash : "";
}

} // namespace

std::string thresholdText(float iso) { return numberText(iso); }

Expected<BoneVolume> readBoneVolume(const std::filesystem::path& path, Progress* progress)
{
    auto hash = hashWhileReading(path);
    auto volume = readVolume(path, progress);
    if (!volume) {
        return Error{volume.error()};
    }
    BoneVolume read;
    read.range = isoRange(*volume); // a pass over every voxel: once per volume, not per threshold
    read.voxels = std::make_shared<const Volume>(std::move(*volume));
    read.hash = hashText(hash);
    return read;
}

Expected<LoadedMesh> loadBoneMesh(const SurfaceSource& source, Progress* progress)
{
    if (Status checked = checkSource(source); !checked) {
        return Error{checked.error()}; // before reading: a bad setting is the user's first problem
    }
    if (!isVolumePath(source.path)) {
        auto loaded = loadSurfaceFile(source, progress);
        if (loaded) {
            withoutThreshold(source, loaded->report);
        }
        return loaded;
    }
    auto volume = readVolume(source.path, progress);
    if (!volume) {
        return Error{volume.error()};
    }
    return volumeMesh(*volume, source, progress);
}

Expected<Bone> loadBone(const SurfaceSource& source, Progress* progress)
{
    if (Status checked = checkSource(source); !checked) {
        return Error{checked.error()};
    }
    const Stopwatch clock;
    if (isVolumePath(source.path)) {
        auto volume = readBoneVolume(source.path, progress);
        if (!volume) {
            return Error{volume.error()};
        }
        const double readMs = clock.elapsedMs();
        auto bone = boneFromVolume(*volume, source, progress);
        if (bone) {
            bone->readMs += readMs;
        }
        return bone;
    }
    auto hash = hashWhileReading(source.path);
    auto loaded = loadSurfaceFile(source, progress);
    if (!loaded) {
        return Error{loaded.error()};
    }
    const SurfaceSource kept = withoutThreshold(source, loaded->report);
    auto bone = boneFromMesh(std::make_shared<const TriMesh>(std::move(loaded->mesh)), std::move(loaded->report),
                             kept, clock.elapsedMs());
    if (bone) {
        bone->hash = hashText(hash);
    }
    return bone;
}

Expected<Bone> boneFromVolume(const BoneVolume& volume, const SurfaceSource& source, Progress* progress)
{
    auto mesh = volumeSurfaceMesh(volume, source, progress);
    if (!mesh) {
        return Error{mesh.error()};
    }
    return boneFromVolumeMesh(volume, std::move(*mesh), source);
}

Expected<VolumeMesh> volumeSurfaceMesh(const BoneVolume& volume, const SurfaceSource& source, Progress* progress)
{
    const Stopwatch clock;
    auto loaded = volumeMesh(*volume.voxels, source, progress);
    if (!loaded) {
        return Error{loaded.error()};
    }
    return VolumeMesh{std::make_shared<const TriMesh>(std::move(loaded->mesh)), std::move(loaded->report),
                      clock.elapsedMs()};
}

Expected<Bone> boneFromVolumeMesh(const BoneVolume& volume, VolumeMesh mesh, const SurfaceSource& source)
{
    auto bone = boneFromMesh(std::move(mesh.mesh), std::move(mesh.report), source, mesh.extractMs);
    if (bone) {
        bone->volume = volume;
        bone->hash = volume.hash;
    }
    return bone;
}

} // namespace platefit
