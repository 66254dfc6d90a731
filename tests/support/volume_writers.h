// Test volumes written by the tests themselves: analytic fields (see
// support/synthetic_volumes.h) encoded as any voxel type and saved in every
// format the readers understand. A Volume's frame is platefit's world, LPS; each
// writer stores it in its format's own frame (NIfTI: RAS; NRRD: the space asked
// for), so reading it back must give the same patient positions.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "support/synthetic_volumes.h"
#include "volume/volume.h"

namespace platefit::test {

// How the field's mm values are stored: stored = round(scale * value + offset),
// clamped to the type's range. The surface value == 0 is at stored == offset.
struct Encoding {
    VoxelType type = VoxelType::Int16;
    float scale = 100.0f;
    float offset = 0.0f;
    bool bigEndian = false;
};

std::vector<char> encodeVoxels(const Volume& volume, const Encoding& encoding);

// The signs that take LPS coordinates to a NRRD space's (named in any case):
// right-anterior-superior flips x and y, left-anterior-superior flips y. Any other name (scanner-xyz,
// 3D-right-handed, or one that is no space at all) gets the LPS numbers.
glm::vec3 lpsToSpace(const std::string& space);

// gzip: compress the data (NRRD: encoding gzip; INR, NIfTI: the whole file).
// space: the NRRD space field, or empty for none.
void writeNrrd(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
               bool gzip = false, bool detached = false,
               const std::string& space = "left-posterior-superior");
// The transform, in RAS, goes into the sform, or into the qform alone when qform
// is set (the direction must then be orthonormal; a mirrored one gets qfac -1).
void writeNifti(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
                bool gzip = false, bool qform = false);
// anatomicalOrientation: the AnatomicalOrientation line's code, or empty for none.
void writeMetaImage(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
                    bool compressed = false, const std::string& anatomicalOrientation = "");
// INR holds no direction or origin, only the spacing.
void writeInr(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
              bool gzip = false);
// One file per slice, 16-bit signed, with the rescale slope and intercept given;
// values are stored as (hu - intercept) / slope.
void writeDicomSeries(const std::filesystem::path& folder, const Volume& volume, const std::string& seriesUid,
                      float slope = 1.0f, float intercept = -1024.0f, const std::string& prefix = "slice");

void writeGzip(const std::filesystem::path& path, const std::string& bytes);
std::string zlibCompress(std::string_view bytes);
// An 8 x 7 x 6 volume holding a ball, for the tests of bad files.
Volume smallBallVolume();
std::string readAll(const std::filesystem::path& path);

} // namespace platefit::test
