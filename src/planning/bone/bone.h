// The bone: the one home for reading the patient's bone, whatever the user
// points at. A surface file (STL, OBJ) is loaded as it is; a CT volume (NRRD,
// NIfTI, MetaImage, INR, a DICOM folder) is read and turned into its
// isosurface at a bone threshold. Either way the result is one Bone: where it
// came from, its mesh and Surface (the BVH), what loading noted, and the hash
// of the files it was read from. The CLI and the viewer both load it here.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/expected.h"
#include "core/progress.h"
#include "mesh/mesh_io.h"
#include "planning/bone/surface.h"
#include "volume/volume.h"

namespace platefit {

// The patient frame a surface file's coordinates are in. platefit works in LPS,
// DICOM's patient coordinates (+x the patient's left, +y posterior, +z
// superior); a surface file carries no orientation and is read as LPS unless
// declared RAS (an older 3D Slicer export, say), which is mirrored in x and y.
// A CT volume's orientation comes from its header (the readers convert it).
enum class SurfaceSpace { Lps, Ras };

const char* spaceName(SurfaceSpace space); // "LPS" / "RAS"
std::optional<SurfaceSpace> parseSpace(std::string_view name);

// Where a bone comes from, as a plan records it.
struct SurfaceSource {
    std::filesystem::path path;
    float scale = 1.0f;                      // positions are multiplied by this
    std::optional<float> iso = std::nullopt; // a CT volume's bone threshold; empty for a surface file
    int step = 1;                            // voxel step for volumes (1: full resolution)
    bool allPieces = false;                  // keep every piece of a volume's surface, not only the largest
    SurfaceSpace space = SurfaceSpace::Lps;  // a surface file's frame (volumes: always from the header)

    bool operator==(const SurfaceSource&) const = default;
};

// Bone thresholds in Hounsfield units for CT.
inline constexpr float boneHu = 300.0f;
inline constexpr float denseBoneHu = 700.0f;

// A threshold as a user types it: "bone" (300 HU), "dense-bone" (700 HU) or a
// finite number. The message names no option: the caller says where it was typed.
Expected<float> parseThreshold(std::string_view text);
// A threshold as messages and plans show it: "2.9", "300".
std::string thresholdText(float iso);

// The values of a volume and a threshold to start from: bone (300 HU) when the
// values look like CT in Hounsfield units (air near -1000, bone above 1000),
// else the middle of the range.
struct IsoRange {
    float low = 0.0f;
    float high = 0.0f;
    float suggested = 0.0f;
};
IsoRange isoRange(const Volume& volume);

// A CT volume read for its bone, before its threshold is chosen (the viewer
// reads it once and extracts it at every threshold the user tries).
struct BoneVolume {
    std::shared_ptr<const Volume> voxels;
    IsoRange range;   // scanned once, when it is read
    std::string hash; // hashBoneSource of the files it was read from (empty: unknown)
};

struct Bone {
    SurfaceSource source; // what it was made from (a surface file's has no threshold)
    std::shared_ptr<const Surface> surface;
    std::optional<BoneVolume> volume; // a CT volume's voxels, kept so its threshold can change
    LoadReport report;                // what loading noted: warnings, counts
    std::string hash;                 // of its input when it was read (empty: unknown), as plans record it
    double readMs = 0.0;              // reading and cleaning (for a volume: and its isosurface)
    double bvhMs = 0.0;               // building the Surface

    const TriMesh& mesh() const { return surface->mesh(); }
};

// The checks of a source that need no file: a positive, finite scale; a
// threshold for a CT volume; a step of 1 or more.
Status checkSource(const SurfaceSource& source);

// Reads a CT volume and notes its value range and hash.
Expected<BoneVolume> readBoneVolume(const std::filesystem::path& path, Progress* progress = nullptr);

// The bone's mesh alone, without the BVH or the hash (convert and the benchmarks).
// Reading a volume and its isosurface are told to progress (see readVolume, extractIsosurface).
Expected<LoadedMesh> loadBoneMesh(const SurfaceSource& source, Progress* progress = nullptr);

// The bone, ready to plan on. A threshold given for a surface file is dropped with a warning.
Expected<Bone> loadBone(const SurfaceSource& source, Progress* progress = nullptr);

// The bone of a volume already read (source.path names it) at source.iso,
// with source's step and pieces.
Expected<Bone> boneFromVolume(const BoneVolume& volume, const SurfaceSource& source, Progress* progress = nullptr);

// boneFromVolume in its two halves, so the surface can be shown before its BVH
// is built: the isosurface (told to progress, which may cancel it) ...
struct VolumeMesh {
    std::shared_ptr<const TriMesh> mesh;
    LoadReport report;
    double extractMs = 0.0;
};
Expected<VolumeMesh> volumeSurfaceMesh(const BoneVolume& volume, const SurfaceSource& source,
                                       Progress* progress = nullptr);
// ... and the Surface (BVH) over it: the bone.
Expected<Bone> boneFromVolumeMesh(const BoneVolume& volume, VolumeMesh mesh, const SurfaceSource& source);

} // namespace platefit
