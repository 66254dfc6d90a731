// Drawing the report's pictures (see report_pictures.h).
#include "report/detail/report_pictures.h"

#include "planning/pipeline/export_plates.h"
#include "render/png_writer.h"
#include "report/detail/egl_context.h"

namespace platefit {

std::filesystem::path picturePath(const std::filesystem::path& report, std::size_t number,
                                  const std::string& article)
{
    // Named as export --separate names a plate's STL, with .png.
    std::filesystem::path png = report;
    return separatePlatePath(png.replace_extension(".png"), number, article);
}

PicturesDrawn drawPictures(const TriMesh& bone, const std::vector<PictureJob>& jobs,
                           const PictureOptions& options, Progress* progress)
{
    PicturesDrawn drawn;
    drawn.png.resize(jobs.size());
    if (jobs.empty()) {
        return drawn;
    }
    auto context = EglContext::create();
    if (!context) {
        drawn.warnings.push_back("no pictures: " + context.error());
        return drawn;
    }
    auto pictures = PlatePictures::create(bone, options);
    if (!pictures) {
        drawn.warnings.push_back("no pictures: " + pictures.error());
        return drawn;
    }
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        reportProgress(progress, "pictures", double(i) / double(jobs.size()));
        const PictureJob& job = jobs[i];
        auto pixels = (*pictures)->draw(*job.geometry);
        const glm::ivec2 size = (*pictures)->size();
        auto png = pixels ? encodePng(size.x, size.y, *pixels) : Expected<std::string>(Error{pixels.error()});
        if (!png) {
            drawn.warnings.push_back("no picture of plate " + std::to_string(job.number) + ": " +
                                     png.error());
            continue;
        }
        drawn.png[i] = std::move(*png);
    }
    reportProgress(progress, "pictures", 1.0);
    return drawn;
}

} // namespace platefit
