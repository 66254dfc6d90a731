// The pictures beside a report: one PNG per built plate, drawn in an EGL
// context of their own (egl_context.h). No context, no pictures: the report
// is written without them and says why.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "planning/pipeline/plate_pipeline.h"
#include "report/detail/plate_pictures.h"

namespace platefit {

struct PictureJob {
    std::size_t number = 0; // the plate's, from 1
    std::string id;
    const PlateGeometry* geometry = nullptr; // built (implant and fit)
};

struct PicturesWritten {
    std::vector<std::optional<std::filesystem::path>> files; // per job: its PNG, or none
    std::vector<std::string> warnings;                       // why some or all are missing
};

// REPORT.md's picture of plate `number`: REPORT_2_M-4322.png beside it.
std::filesystem::path picturePath(const std::filesystem::path& report, std::size_t number,
                                  const std::string& article);

// Draws and writes every job's picture beside the report. A picture that
// cannot be drawn (no EGL, no GL 3.3) is a warning; fails only when a PNG
// cannot be written.
Expected<PicturesWritten> writePictures(const TriMesh& bone, const std::vector<PictureJob>& jobs,
                                        const std::filesystem::path& report,
                                        const PictureOptions& options = {});

} // namespace platefit
