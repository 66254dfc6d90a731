// Voxel type conversion, the choice of reader by file name and the files it reads.
#include "volume/volume.h"
#include "core/file_formats.h"
#include "core/file_io.h"
#include "core/limits.h"
#include "core/number_text.h"
#include "volume/detail/volume_io.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace platefit {

glm::mat3 Volume::linear() const
{
    return glm::mat3(direction[0] * spacing.x, direction[1] * spacing.y, direction[2] * spacing.z);
}

void flipWorldAxes(VolumeHeader& header, glm::vec3 signs)
{
    header.origin *= signs;
    header.lpsFromFile *= signs;
    for (int a = 0; a < 3; ++a) {
        header.direction[a] *= signs;
    }
}

std::size_t voxelBytes(VoxelType type)
{
    switch (type) {
    case VoxelType::Int8:
    case VoxelType::UInt8: return 1;
    case VoxelType::Int16:
    case VoxelType::UInt16: return 2;
    case VoxelType::Int32:
    case VoxelType::UInt32:
    case VoxelType::Float32: return 4;
    case VoxelType::Float64: return 8;
    }
    return 1;
}

std::string voxelTypeName(VoxelType type)
{
    switch (type) {
    case VoxelType::Int8: return "int8";
    case VoxelType::UInt8: return "uint8";
    case VoxelType::Int16: return "int16";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Int32: return "int32";
    case VoxelType::UInt32: return "uint32";
    case VoxelType::Float32: return "float";
    case VoxelType::Float64: return "double";
    }
    return "?";
}

namespace {

template <class U> U swapBytes(U v)
{
    U r = 0;
    for (std::size_t b = 0; b < sizeof(U); ++b) {
        r = U((r << 8) | (v & 0xff));
        v = U(v >> 8);
    }
    return r;
}

// T is the stored type, U the unsigned integer of the same size (for swapping).
template <class T, class U> void convertAs(const char* bytes, std::size_t count, bool swap, float* out)
{
    static_assert(sizeof(T) == sizeof(U));
    if (!swap) {
        for (std::size_t i = 0; i < count; ++i) {
            T v;
            std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
            out[i] = float(v);
        }
        return;
    }
    for (std::size_t i = 0; i < count; ++i) {
        U u;
        std::memcpy(&u, bytes + i * sizeof(U), sizeof(U));
        out[i] = float(std::bit_cast<T>(swapBytes(u)));
    }
}

} // namespace

void convertVoxels(const char* bytes, std::size_t count, VoxelType type, bool bigEndian, float* out)
{
    const bool swap = bigEndian != (std::endian::native == std::endian::big);
    switch (type) {
    case VoxelType::Int8: convertAs<std::int8_t, std::uint8_t>(bytes, count, false, out); break;
    case VoxelType::UInt8: convertAs<std::uint8_t, std::uint8_t>(bytes, count, false, out); break;
    case VoxelType::Int16: convertAs<std::int16_t, std::uint16_t>(bytes, count, swap, out); break;
    case VoxelType::UInt16: convertAs<std::uint16_t, std::uint16_t>(bytes, count, swap, out); break;
    case VoxelType::Int32: convertAs<std::int32_t, std::uint32_t>(bytes, count, swap, out); break;
    case VoxelType::UInt32: convertAs<std::uint32_t, std::uint32_t>(bytes, count, swap, out); break;
    case VoxelType::Float32: convertAs<float, std::uint32_t>(bytes, count, swap, out); break;
    case VoxelType::Float64: convertAs<double, std::uint64_t>(bytes, count, swap, out); break;
    }
}

Expected<int> volumeAxis(const std::filesystem::path& path, std::string_view what, double value)
{
    if (!(value <= double(limits::kMaxVolumeAxis)) || value != std::floor(value)) {
        return fail(cannotRead(path) + std::string(what) + " must be a whole number of voxels up to " +
                    std::to_string(limits::kMaxVolumeAxis) + ", not " + numberText(value));
    }
    // Zero and below stand for "no size": voxelDataBytes says so.
    return value < 1.0 ? 0 : int(value);
}

Expected<std::size_t> voxelDataBytes(const std::filesystem::path& path, const VolumeHeader& header)
{
    const std::string name = cannotRead(path);
    const glm::ivec3 d = header.dims;
    if (d.x < 1 || d.y < 1 || d.z < 1) {
        return fail(name + "the header gives no positive size for all three dimensions");
    }
    if (d.x < 2 || d.y < 2 || d.z < 2) {
        return fail(name + "a volume needs at least 2 voxels along each axis");
    }
    if (std::max({d.x, d.y, d.z}) > limits::kMaxVolumeAxis) {
        return fail(name + "a volume has at most " + std::to_string(limits::kMaxVolumeAxis) +
                    " voxels along an axis");
    }
    // Each factor is at most 65535, so the product of three fits 64 bits.
    const std::uint64_t count = std::uint64_t(d.x) * std::uint64_t(d.y) * std::uint64_t(d.z);
    if (count > limits::kMaxVoxels) {
        return fail(name + "the header claims " + std::to_string(d.x) + " x " + std::to_string(d.y) + " x " +
                    std::to_string(d.z) + " = " + std::to_string(count) + " voxels, more than the " +
                    std::to_string(limits::kMaxVoxels) + " platefit reads");
    }
    for (int a = 0; a < 3; ++a) {
        if (!(header.spacing[a] > 0.0f) || !std::isfinite(header.spacing[a])) {
            return fail(name + "voxel spacing must be positive and finite");
        }
        const glm::vec3 axis = header.direction[a];
        if (!std::isfinite(header.origin[a]) || !std::isfinite(axis.x) || !std::isfinite(axis.y) ||
            !std::isfinite(axis.z)) {
            return fail(name + "the origin and axis directions must be finite numbers");
        }
    }
    return std::size_t(count) * voxelBytes(header.type);
}

Expected<Volume> volumeFromBytes(const std::filesystem::path& path, const VolumeHeader& header,
                                 const char* bytes, std::size_t available, Progress* progress)
{
    const Expected<std::size_t> needed = voxelDataBytes(path, header);
    if (!needed) {
        return Error{needed.error()};
    }
    if (available < *needed) {
        return fail(cannotRead(path) + "data ends after " + std::to_string(available) + " of " +
                    std::to_string(*needed) + " bytes");
    }
    Volume volume;
    volume.dims = header.dims;
    volume.spacing = header.spacing;
    volume.origin = header.origin;
    volume.direction = header.direction;
    volume.notes = header.notes;
    volume.orientationAssumed = header.orientationAssumed;
    volume.warnings = header.warnings;
    volume.lpsFromFile = header.lpsFromFile;
    const std::size_t count = volume.voxelCount();
    volume.values.reserve(count);
    adviseHugePages(volume.values.data(), count * sizeof(float));
    volume.values.resize(count);
    // In pieces of 1 M voxels, each told to progress.
    constexpr std::size_t piece = std::size_t(1) << 20;
    const std::size_t size = voxelBytes(header.type);
    for (std::size_t begin = 0; begin < count; begin += piece) {
        const std::size_t n = std::min(piece, count - begin);
        convertVoxels(bytes + begin * size, n, header.type, header.bigEndian, volume.values.data() + begin);
        reportProgress(progress, "reading", double(begin + n) / double(count));
    }
    if (header.slope != 1.0f || header.intercept != 0.0f) {
        for (float& v : volume.values) {
            v = header.slope * v + header.intercept;
        }
    }
    return volume;
}

namespace {

std::optional<FileFormatId> formatOf(const std::filesystem::path& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        return FileFormatId::Dicom;
    }
    const FileFormat* format = formatOfName(path);
    if (format == nullptr || format->kind != FileKind::Volume) {
        return std::nullopt;
    }
    return format->id;
}

} // namespace

bool isVolumePath(const std::filesystem::path& path) { return formatOf(path).has_value(); }

Expected<Volume> readVolume(const std::filesystem::path& path, Progress* progress)
{
    switch (formatOf(path).value_or(FileFormatId::Plan)) {
    case FileFormatId::Nrrd: return readNrrd(path, progress);
    case FileFormatId::Nifti: return readNifti(path, progress);
    case FileFormatId::MetaImage: return readMetaImage(path, progress);
    case FileFormatId::Inr: return readInr(path, progress);
    case FileFormatId::Dicom: {
        auto volume = readDicomSeries(path);
        reportProgress(progress, "reading", 1.0);
        return volume;
    }
    default: break; // not a volume
    }
    return fail(cannotRead(path) + "not a volume (expected " + endingsOf(FileKind::Volume) +
                " or a DICOM folder)");
}

Expected<std::vector<std::filesystem::path>> volumeFiles(const std::filesystem::path& path)
{
    const auto withDataFile =
        [&](const Expected<HeaderedFile>& header) -> Expected<std::vector<std::filesystem::path>> {
        if (!header) {
            return fail(header.error());
        }
        std::vector<std::filesystem::path> files{path};
        if (header->dataFile) {
            files.push_back(*header->dataFile);
        }
        return files;
    };
    switch (formatOf(path).value_or(FileFormatId::Plan)) {
    case FileFormatId::Nrrd: return withDataFile(openNrrd(path));
    case FileFormatId::MetaImage: return withDataFile(openMetaImage(path));
    case FileFormatId::Dicom: return dicomSeriesFiles(path);
    default: break; // a file that holds its voxels, or not a volume
    }
    return std::vector<std::filesystem::path>{path};
}

} // namespace platefit
