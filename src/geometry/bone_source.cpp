// Surface files through the mesh reader, volumes through a volume reader and the isosurface.
#include "geometry/bone_source.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "geometry/isosurface.h"

namespace platefit {

Expected<float> parseIso(std::string_view text)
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
        return fail("--iso must be a number, 'bone' (300 HU) or 'dense-bone' (700 HU), not '" +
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

namespace {

// The threshold of a volume's extraction, once its options are checked.
Expected<float> extractionIso(const SurfaceSource& source)
{
    if (source.step < 1) {
        return fail("--step must be 1 or more");
    }
    return parseIso(source.iso);
}

} // namespace

Expected<LoadedMesh> loadBoneSurface(const SurfaceSource& source)
{
    if (!isVolumePath(source.path)) {
        Expected<LoadedMesh> loaded = loadMesh(source.path, LoadOptions{source.scale});
        if (loaded && !source.iso.empty()) {
            loaded->report.warnings.push_back("--iso is ignored: '" + source.path.string() +
                                              "' is a surface, not a volume");
        }
        return loaded;
    }
    const Expected<Volume> volume = readBoneVolume(source);
    if (!volume) {
        return fail(volume.error());
    }
    return volumeSurface(*volume, source);
}

Expected<Volume> readBoneVolume(const SurfaceSource& source)
{
    if (source.iso.empty()) {
        return fail("'" + source.path.string() +
                    "' is a CT volume: pass --iso VALUE (or --iso bone for 300 HU) to choose the "
                    "bone threshold");
    }
    if (const Expected<float> iso = extractionIso(source); !iso) {
        return fail(iso.error()); // before reading: a bad option is the user's first problem
    }
    return readVolume(source.path);
}

Expected<LoadedMesh> volumeSurface(const Volume& volume, const SurfaceSource& source)
{
    const Expected<float> iso = extractionIso(source);
    if (!iso) {
        return fail(iso.error());
    }
    Isosurface surface = extractIsosurface(volume, {*iso, source.step, !source.allPieces});
    if (surface.mesh.empty()) {
        const IsoRange range = isoRange(volume);
        return fail("'" + source.path.string() + "' has no surface at iso " + source.iso +
                    " (its values run from " + std::to_string(range.low) + " to " +
                    std::to_string(range.high) + ")");
    }
    LoadedMesh loaded;
    loaded.report.trianglesRead = surface.mesh.triangles.size();
    if (surface.piecesDropped > 0) {
        loaded.report.warnings.push_back("kept the largest of " + std::to_string(surface.pieces) +
                                         " pieces of the surface (use --all-pieces to keep them all)");
    }
    loaded.mesh = std::move(surface.mesh);
    // A volume's header can give its spacing in other units than mm, as a surface file can.
    if (Status checked = checkBoneSurface(source.path, source.scale, loaded); !checked) {
        return fail(checked.error());
    }
    if (source.scale != 1.0f) {
        scaleMesh(loaded.mesh, source.scale);
    }
    return loaded;
}

} // namespace platefit
