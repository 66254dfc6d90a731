// Test volumes written by the tests themselves: analytic fields (see
// support/synthetic_volumes.h) encoded as any voxel type and saved in every
// format the readers understand.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "geometry/volume.h"
#include "support/synthetic_volumes.h"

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

// gzip: compress the data (NRRD: encoding gzip; INR, NIfTI: the whole file).
void writeNrrd(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
               bool gzip = false, bool detached = false);
// The transform goes into the sform, or into the qform when the direction is a rotation and qform is set.
void writeNifti(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
                bool gzip = false, bool qform = false);
void writeMetaImage(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
                    bool compressed = false);
// INR holds no direction or origin, only the spacing.
void writeInr(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
              bool gzip = false);
// One file per slice, 16-bit signed, with the rescale slope and intercept given;
// values are stored as (hu - intercept) / slope.
void writeDicomSeries(const std::filesystem::path& folder, const Volume& volume, const std::string& seriesUid,
                      float slope = 1.0f, float intercept = -1024.0f, const std::string& prefix = "slice");

void writeGzip(const std::filesystem::path& path, const std::string& bytes);
std::string readAll(const std::filesystem::path& path);

} // namespace platefit::test
