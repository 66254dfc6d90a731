// Writing the report's pictures (see report_pictures.h).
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

Expected<PicturesWritten> writePictures(const TriMesh& bone, const std::vector<PictureJob>& jobs,
                                        const std::filesystem::path& report, const PictureOptions& options)
{
    PicturesWritten written;
    written.files.resize(jobs.size());
    if (jobs.empty()) {
        return written;
    }
    auto context = EglContext::create();
    if (!context) {
        written.warnings.push_back("no pictures: " + context.error());
        return written;
    }
    auto pictures = PlatePictures::create(bone, options);
    if (!pictures) {
        written.warnings.push_back("no pictures: " + pictures.error());
        return written;
    }
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const PictureJob& job = jobs[i];
        auto pixels = (*pictures)->draw(*job.geometry);
        if (!pixels) {
            written.warnings.push_back("no picture of plate " + std::to_string(job.number) + ": " +
                                       pixels.error());
            continue;
        }
        const auto path = picturePath(report, job.number, job.id);
        const glm::ivec2 size = (*pictures)->size();
        if (Status saved = writePng(path, size.x, size.y, *pixels); !saved) {
            return Error{saved.error()};
        }
        written.files[i] = path;
    }
    return written;
}

} // namespace platefit
