// CT volumes in memory: a grid of float voxel values (converted from whatever type
// the file stores) with the index-to-world transform, so positions come out in mm
// in LPS, DICOM's patient coordinates (+x the patient's left, +y posterior, +z
// superior): every reader converts its file's world frame to it and says how.
// Readers for NRRD, NIfTI-1, MetaImage, INRIMAGE-4 and DICOM series fill it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "core/progress.h"

namespace platefit {

struct Volume {
    glm::ivec3 dims{0};        // voxels along i, j, k (i fastest in values)
    glm::vec3 spacing{1.0f};   // mm between voxel centres along i, j, k
    glm::vec3 origin{0.0f};    // world position of voxel (0, 0, 0)
    glm::mat3 direction{1.0f}; // columns: unit world directions of the i, j, k axes
    std::vector<float> values;

    // What the reader has to say about orientation, for the load report; short
    // sentences without the file's name (the caller knows which file it read).
    // notes: each reader gives one, starting "orientation: ", saying which frame
    //   the file gave and how it became LPS, e.g. "orientation: NRRD space
    //   right-anterior-superior (RAS), converted to LPS".
    // orientationAssumed: the file gave no patient frame (INR, a NRRD without a
    //   space or with scanner-xyz or 3D-right-handed, a NIfTI with neither sform nor
    //   qform) and was read as LPS; the note says so, and it is worth showing.
    // warnings: the file contradicts itself about orientation and the reader chose
    //   one reading (a MetaImage AnatomicalOrientation that disagrees with its
    //   TransformMatrix); each says which it used.
    std::vector<std::string> notes;
    bool orientationAssumed = false;
    std::vector<std::string> warnings;
    // The signs the reader applied to go from the file's own world frame to LPS
    // (NIfTI's RAS: -1, -1, 1): plans saved before platefit read every frame as
    // LPS hold positions in the file's frame, and are moved by these.
    glm::vec3 lpsFromFile{1.0f};

    std::size_t voxelCount() const { return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z); }
    float at(int i, int j, int k) const
    {
        return values[(std::size_t(k) * std::size_t(dims.y) + std::size_t(j)) * std::size_t(dims.x) +
                      std::size_t(i)];
    }
    // world = linear() * index + origin
    glm::mat3 linear() const;
    glm::vec3 toWorld(glm::vec3 index) const { return linear() * index + origin; }
};

// How voxels are stored on disk.
enum class VoxelType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t voxelBytes(VoxelType type);
std::string voxelTypeName(VoxelType type);

// Converts count voxels stored at bytes into floats, swapping bytes when the
// file's byte order is not the machine's.
void convertVoxels(const char* bytes, std::size_t count, VoxelType type, bool bigEndian, float* out);

// The grid a header describes before its data is read.
struct VolumeHeader {
    glm::ivec3 dims{0};
    glm::vec3 spacing{1.0f};
    glm::vec3 origin{0.0f};
    glm::mat3 direction{1.0f};
    VoxelType type = VoxelType::UInt8;
    bool bigEndian = false;
    float slope = 1.0f; // value = slope * stored + intercept
    float intercept = 0.0f;
    // Passed on to the Volume as they are (see Volume).
    std::vector<std::string> notes;
    bool orientationAssumed = false;
    std::vector<std::string> warnings;
    glm::vec3 lpsFromFile{1.0f};
};

// Moves a header's world frame into LPS by flipping world axes: signs (-1, -1, 1)
// from RAS, (1, -1, 1) from LAS. Origin and axis directions flip alike, so the
// grid's voxels keep their patient positions. One flip (LAS) mirrors the frame:
// the isosurface sees the negative determinant and turns its triangles to stay outward.
void flipWorldAxes(VolumeHeader& header, glm::vec3 signs);

// A size the header gives along one axis, as a dimension: a whole number up to
// limits::kMaxVolumeAxis (a double far out of int's range is refused, not
// converted; zero and below give 0). `what` names the field in the message.
Expected<int> volumeAxis(const std::filesystem::path& path, std::string_view what, double value);

// The bytes of voxel data a header needs, once its dimensions pass the limits
// (each at least 2, at most limits::kMaxVolumeAxis, at most limits::kMaxVoxels
// in all) and its spacing, origin and axes are finite. Readers call it before
// reading or inflating any data, so a header's claim never allocates.
Expected<std::size_t> voxelDataBytes(const std::filesystem::path& path, const VolumeHeader& header);

// Fills a Volume from a header and the voxel bytes that follow it (checked by
// voxelDataBytes); fails with "data ends after N of M bytes" when the bytes are
// too few.
// Converting the voxels is told to progress as "reading" (the file is mapped,
// so its pages are read as they are converted).
Expected<Volume> volumeFromBytes(const std::filesystem::path& path, const VolumeHeader& header,
                                 const char* bytes, std::size_t available, Progress* progress = nullptr);

// True when the path names a format readVolume understands (by extension, or a folder).
bool isVolumePath(const std::filesystem::path& path);

// Reads a volume, choosing the reader by extension (.nrrd/.nhdr, .nii/.nii.gz,
// .mhd/.mha, .inr/.inr.gz) or, for a folder, as a DICOM series. How far it is
// goes to progress ("reading"; a DICOM series says only when it is done).
Expected<Volume> readVolume(const std::filesystem::path& path, Progress* progress = nullptr);

Expected<Volume> readNrrd(const std::filesystem::path& path, Progress* progress = nullptr);
Expected<Volume> readNifti(const std::filesystem::path& path, Progress* progress = nullptr);
Expected<Volume> readMetaImage(const std::filesystem::path& path, Progress* progress = nullptr);
Expected<Volume> readInr(const std::filesystem::path& path, Progress* progress = nullptr);
// A folder of slices, or one slice file naming its folder.
Expected<Volume> readDicomSeries(const std::filesystem::path& folder);

// Every file a volume is read from, so that a change to any of them can be
// noticed: the file itself and the data file a .nhdr or .mhd header names; for
// a DICOM series every regular file of its folder, sorted by name.
Expected<std::vector<std::filesystem::path>> volumeFiles(const std::filesystem::path& path);

} // namespace platefit
