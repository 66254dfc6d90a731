// DICOM series (a folder of slices) through GDCM: one series only, slices sorted
// along the slice normal by Image Position (Patient), gaps reported, each slice's
// rescale slope and intercept applied so CT values are Hounsfield units. Image
// Position and Orientation (Patient) are in LPS, platefit's world, as they are.
#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <gdcmDirectory.h>
#include <gdcmImageReader.h>
#include <gdcmScanner.h>

#include "volume/detail/volume_io.h"
#include "volume/volume.h"

namespace platefit {

namespace {

struct Slice {
    std::string file;
    glm::dvec3 position;
    double along = 0.0; // position along the slice normal
};

std::optional<std::vector<double>> dicomNumbers(const char* value)
{
    if (!value) {
        return std::nullopt;
    }
    std::string text(value);
    std::replace(text.begin(), text.end(), '\\', ' ');
    return parseNumbers(text);
}

std::optional<VoxelType> dicomType(const gdcm::PixelFormat& format)
{
    switch (format.GetScalarType()) {
    case gdcm::PixelFormat::INT8: return VoxelType::Int8;
    case gdcm::PixelFormat::UINT8: return VoxelType::UInt8;
    case gdcm::PixelFormat::INT16: return VoxelType::Int16;
    case gdcm::PixelFormat::UINT16: return VoxelType::UInt16;
    case gdcm::PixelFormat::INT32: return VoxelType::Int32;
    case gdcm::PixelFormat::UINT32: return VoxelType::UInt32;
    case gdcm::PixelFormat::FLOAT32: return VoxelType::Float32;
    case gdcm::PixelFormat::FLOAT64: return VoxelType::Float64;
    default: return std::nullopt;
    }
}

std::string fileName(const std::string& file) { return std::filesystem::path(file).filename().string(); }

// A slice file stands for the folder it is in.
std::filesystem::path seriesFolder(const std::filesystem::path& input)
{
    std::error_code ec;
    return std::filesystem::is_directory(input, ec) ? input : input.parent_path();
}

std::string cannotReadSeries(const std::filesystem::path& folder)
{
    return "cannot read DICOM series '" + folder.string() + "': ";
}

} // namespace

Expected<std::vector<std::filesystem::path>> dicomSeriesFiles(const std::filesystem::path& input)
{
    const std::filesystem::path folder = seriesFolder(input);
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    // The reader scans every file of the folder (not its subfolders) for slices.
    for (auto it = std::filesystem::directory_iterator(folder, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec)) {
            files.push_back(it->path());
        }
    }
    if (ec) {
        return fail(cannotReadSeries(folder) + "cannot list the folder (" + ec.message() + ")");
    }
    std::sort(files.begin(), files.end());
    return files;
}

Expected<Volume> readDicomSeries(const std::filesystem::path& input)
{
    std::error_code ec;
    const std::filesystem::path folder = seriesFolder(input);
    const std::string name = cannotReadSeries(folder);
    if (!std::filesystem::is_directory(folder, ec)) {
        return fail(name + "no such folder");
    }
    const gdcm::Tag seriesTag(0x0020, 0x000e);
    const gdcm::Tag positionTag(0x0020, 0x0032);
    const gdcm::Tag orientationTag(0x0020, 0x0037);
    // Only the folder's regular files: a FIFO among them would block the scan.
    const Expected<std::vector<std::filesystem::path>> paths = dicomSeriesFiles(folder);
    if (!paths) {
        return Error{paths.error()};
    }
    gdcm::Directory::FilenamesType files;
    for (const std::filesystem::path& file : *paths) {
        files.push_back(file.string());
    }
    gdcm::Scanner scanner;
    scanner.AddTag(seriesTag);
    scanner.AddTag(positionTag);
    scanner.AddTag(orientationTag);
    if (!scanner.Scan(files)) {
        return fail(name + "scanning the folder failed");
    }
    std::map<std::string, std::vector<Slice>> series;
    std::optional<std::vector<double>> orientation;
    for (const std::string& file : scanner.GetKeys()) {
        const std::optional<std::vector<double>> position =
            dicomNumbers(scanner.GetValue(file.c_str(), positionTag));
        if (!position || position->size() != 3) {
            continue; // not an image slice (e.g. a DICOMDIR)
        }
        const char* uid = scanner.GetValue(file.c_str(), seriesTag);
        series[uid ? uid : ""].push_back({file, {(*position)[0], (*position)[1], (*position)[2]}});
        if (!orientation) {
            orientation = dicomNumbers(scanner.GetValue(file.c_str(), orientationTag));
        }
    }
    if (series.empty()) {
        return fail(name + "no DICOM image slices with an Image Position (Patient) in the folder");
    }
    if (series.size() > 1) {
        std::ostringstream list;
        for (const auto& [uid, slices] : series) {
            list << "\n  series " << uid << ": " << slices.size() << " slices, e.g. "
                 << fileName(slices.front().file);
        }
        return fail(name + "the folder holds " + std::to_string(series.size()) +
                    " series; put one series per folder:" + list.str());
    }
    std::vector<Slice> slices = std::move(series.begin()->second);
    if (slices.size() < 2) {
        return fail(name + "a volume needs at least 2 slices, the folder has 1");
    }
    if (!orientation || orientation->size() != 6) {
        return fail(name + "the slices have no Image Orientation (Patient)");
    }
    const glm::dvec3 row((*orientation)[0], (*orientation)[1], (*orientation)[2]);
    const glm::dvec3 column((*orientation)[3], (*orientation)[4], (*orientation)[5]);
    const glm::dvec3 normal = glm::normalize(glm::cross(row, column));
    for (Slice& s : slices) {
        s.along = glm::dot(s.position, normal);
    }
    std::sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.along < b.along; });
    std::vector<double> gaps;
    for (std::size_t s = 1; s < slices.size(); ++s) {
        gaps.push_back(slices[s].along - slices[s - 1].along);
    }
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double spacing = sorted[sorted.size() / 2];
    for (std::size_t g = 0; g < gaps.size(); ++g) {
        const std::string between = fileName(slices[g].file) + " and " + fileName(slices[g + 1].file);
        if (gaps[g] < 1e-3 * std::max(spacing, 1e-3)) {
            return fail(name + "two slices at the same position: " + between);
        }
        if (std::fabs(gaps[g] - spacing) > 0.25 * spacing) {
            const long missing = std::lround(gaps[g] / spacing) - 1;
            std::ostringstream what;
            what << name << "slices are missing between " << between << " (a gap of " << gaps[g]
                 << " mm where the series has " << spacing << " mm";
            if (missing > 0) {
                what << ": about " << missing << " slice" << (missing > 1 ? "s" : "") << " missing";
            }
            what << ")";
            return fail(what.str());
        }
    }

    Volume volume;
    volume.origin = glm::vec3(slices.front().position);
    volume.direction = glm::mat3(glm::vec3(row), glm::vec3(column), glm::vec3(normal));
    volume.notes.push_back("orientation: DICOM patient coordinates (LPS), used as they are");
    for (std::size_t s = 0; s < slices.size(); ++s) {
        gdcm::ImageReader reader;
        reader.SetFileName(slices[s].file.c_str());
        if (!reader.Read()) {
            return fail(name + "cannot read the image of " + fileName(slices[s].file));
        }
        const gdcm::Image& image = reader.GetImage();
        const std::optional<VoxelType> type = dicomType(image.GetPixelFormat());
        if (!type || image.GetPixelFormat().GetSamplesPerPixel() != 1) {
            return fail(name + "unsupported pixel format '" +
                        std::string(image.GetPixelFormat().GetScalarTypeAsString()) + "' in " +
                        fileName(slices[s].file));
        }
        const glm::ivec3 dims(int(image.GetColumns()), int(image.GetRows()), int(slices.size()));
        if (s == 0) {
            volume.dims = dims;
            volume.spacing =
                glm::vec3(float(image.GetSpacing(0)), float(image.GetSpacing(1)), float(spacing));
            VolumeHeader header;
            header.dims = dims;
            header.spacing = volume.spacing;
            header.origin = volume.origin;
            header.direction = volume.direction;
            // Before the allocation: Rows and Columns are a claim until the pixels are read.
            if (const Expected<std::size_t> needed = voxelDataBytes(folder, header); !needed) {
                return Error{needed.error()};
            }
            volume.values.resize(volume.voxelCount());
        } else if (dims != volume.dims) {
            return fail(name + fileName(slices[s].file) + " has a different image size from " +
                        fileName(slices.front().file));
        }
        const std::size_t count = std::size_t(dims.x) * std::size_t(dims.y);
        std::vector<char> buffer(image.GetBufferLength());
        if (buffer.size() < count * voxelBytes(*type) || !image.GetBuffer(buffer.data())) {
            return fail(name + "the pixel data of " + fileName(slices[s].file) + " is short or unreadable");
        }
        float* out = volume.values.data() + s * count;
        convertVoxels(buffer.data(), count, *type, std::endian::native == std::endian::big, out);
        const float slope = float(image.GetSlope());
        const float intercept = float(image.GetIntercept());
        if (slope != 1.0f || intercept != 0.0f) {
            std::transform(out, out + count, out, [&](float v) { return slope * v + intercept; });
        }
    }
    return volume;
}

} // namespace platefit
