// The report's pictures: one PNG per built plate, drawn in an EGL context of
// their own (egl_context.h) and encoded in memory, to be written beside a
// Markdown report or embedded in an HTML page. No context, no pictures: the
// report is written without them and says why.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "planning/pipeline/plate_pipeline.h"
#include "report/detail/plate_pictures.h"

namespace platefit {

struct PictureJob {
    std::size_t number = 0; // the plate's, from 1
    std::string id;
    const PlateGeometry* geometry = nullptr; // built (implant and fit)
};

struct PicturesDrawn {
    std::vector<std::optional<std::string>> png; // per job: its PNG file's bytes, or none
    std::vector<std::string> warnings;           // why some or all are missing
};

// REPORT.md's picture of plate `number`: REPORT_2_M-4322.png beside it.
std::filesystem::path picturePath(const std::filesystem::path& report, std::size_t number,
                                  const std::string& article);

// Draws every job's picture. One that cannot be drawn (no EGL, no GL 3.3) is a
// warning. progress, when given, hears "pictures" and the fraction drawn.
PicturesDrawn drawPictures(const TriMesh& bone, const std::vector<PictureJob>& jobs,
                           const PictureOptions& options = {}, Progress* progress = nullptr);

} // namespace platefit
