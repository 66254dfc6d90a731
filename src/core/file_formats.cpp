#include "core/file_formats.h"

#include <vector>

#include "core/text_case.h"

namespace platefit {

namespace {

constexpr std::array kFormats{
    FileFormat{FileFormatId::Stl, "STL", FileKind::Mesh, {".stl", ""}},
    FileFormat{FileFormatId::Obj, "OBJ", FileKind::Mesh, {".obj", ""}},
    FileFormat{FileFormatId::Nrrd, "NRRD", FileKind::Volume, {".nrrd", ".nhdr"}},
    FileFormat{FileFormatId::Nifti, "NIfTI", FileKind::Volume, {".nii", ".nii.gz"}},
    FileFormat{FileFormatId::MetaImage, "MetaImage", FileKind::Volume, {".mhd", ".mha"}},
    FileFormat{FileFormatId::Inr, "INR", FileKind::Volume, {".inr", ".inr.gz"}},
    FileFormat{FileFormatId::Dicom, "DICOM", FileKind::Volume, {".dcm", ""}, true},
    FileFormat{FileFormatId::Plan, "platefit plan", FileKind::Plan, {".json", ""}},
};

} // namespace

std::span<const FileFormat> fileFormats() { return kFormats; }

const FileFormat* formatOfName(const std::filesystem::path& path)
{
    const std::string name = lowercase(path.filename().string());
    for (const FileFormat& format : kFormats) {
        for (const std::string_view ending : format.endings) {
            if (!ending.empty() && name.ends_with(ending)) {
                return &format;
            }
        }
    }
    return nullptr;
}

std::string endingsOf(FileKind kind, std::string_view join, std::string_view lastJoin)
{
    std::vector<std::string_view> endings;
    for (const FileFormat& format : kFormats) {
        if (format.kind == kind && !format.alsoFolder) {
            for (const std::string_view ending : format.endings) {
                if (!ending.empty()) {
                    endings.push_back(ending);
                }
            }
        }
    }
    std::string text;
    for (std::size_t i = 0; i < endings.size(); ++i) {
        text += i == 0 ? "" : (i + 1 == endings.size() ? lastJoin : join);
        text += endings[i];
    }
    return text;
}

} // namespace platefit
