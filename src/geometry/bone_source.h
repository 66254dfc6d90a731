// One way in for the bone surface, whatever the user points at: a surface file
// (STL, OBJ) is loaded as it is; a CT volume (NRRD, NIfTI, MetaImage, INR, a DICOM
// folder) is read and turned into the isosurface at the given threshold.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "geometry/expected.h"
#include "geometry/mesh_io.h"
#include "geometry/volume.h"

namespace platefit {

struct SurfaceSource {
    std::filesystem::path path;
    float scale = 1.0f;     // positions are multiplied by this
    std::string iso;        // threshold for volumes: a number, "bone" or "dense-bone"; empty for surfaces
    int step = 1;           // voxel step for volumes (1: full resolution)
    bool allPieces = false; // keep every piece of a volume's surface, not only the largest

    bool operator==(const SurfaceSource&) const = default;
};

// Thresholds in Hounsfield units for CT.
inline constexpr float boneHu = 300.0f;
inline constexpr float denseBoneHu = 700.0f;

// "bone" (300 HU), "dense-bone" (700 HU) or a number.
Expected<float> parseIso(std::string_view text);

// The values of a volume and a threshold to start from: bone (300 HU) when the
// values look like CT in Hounsfield units (air near -1000, bone above 1000),
// else the middle of the range.
struct IsoRange {
    float low = 0.0f;
    float high = 0.0f;
    float suggested = 0.0f;
};
IsoRange isoRange(const Volume& volume);

// Loads the surface; a volume without an iso is an error that says to pass --iso.
Expected<LoadedMesh> loadBoneSurface(const SurfaceSource& source);

// The volume of a source that names one, once its threshold and step are
// checked (a missing or bad --iso is reported before anything is read).
Expected<Volume> readBoneVolume(const SurfaceSource& source);

// The isosurface of a volume already in memory (source.path names it in messages);
// the viewer reads a volume once and extracts it again at other thresholds and steps.
Expected<LoadedMesh> volumeSurface(const Volume& volume, const SurfaceSource& source);

} // namespace platefit
