// NIfTI-1 single files (.nii, .nii.gz): the 348-byte header, either byte order,
// world from the sform (preferred) or the qform quaternion, scl_slope/inter.
// NIfTI's world is RAS whatever the form's code (scanner, aligned, Talairach, MNI),
// so both forms are turned to LPS; a file with neither has no orientation (the
// ANALYZE 7.5 way: spacings only) and is read as LPS.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/file_io.h"
#include "core/limits.h"
#include "core/number_text.h"
#include "volume/detail/volume_io.h"
#include "volume/volume.h"

namespace platefit {

namespace {

constexpr std::size_t headerSize = 348;

// Reads fields of the header in the file's byte order.
class HeaderView {
public:
    HeaderView(const char* bytes, bool swap) : m_bytes(bytes), m_swap(swap) {}

    std::int16_t i16(std::size_t offset) const { return get<std::int16_t, std::uint16_t>(offset); }
    std::int32_t i32(std::size_t offset) const { return get<std::int32_t, std::uint32_t>(offset); }
    float f32(std::size_t offset) const { return get<float, std::uint32_t>(offset); }

private:
    template <class T, class U> T get(std::size_t offset) const
    {
        U u;
        std::memcpy(&u, m_bytes + offset, sizeof(U));
        if (m_swap) {
            U r = 0;
            for (std::size_t b = 0; b < sizeof(U); ++b) {
                r = U((r << 8) | (u & 0xff));
                u = U(u >> 8);
            }
            u = r;
        }
        return std::bit_cast<T>(u);
    }

    const char* m_bytes;
    bool m_swap;
};

std::optional<VoxelType> niftiType(int code)
{
    switch (code) {
    case 2: return VoxelType::UInt8;
    case 4: return VoxelType::Int16;
    case 8: return VoxelType::Int32;
    case 16: return VoxelType::Float32;
    case 64: return VoxelType::Float64;
    case 256: return VoxelType::Int8;
    case 512: return VoxelType::UInt16;
    case 768: return VoxelType::UInt32;
    default: return std::nullopt;
    }
}

void setLinear(VolumeHeader& header, const glm::mat3& linear)
{
    for (int a = 0; a < 3; ++a) {
        header.spacing[a] = glm::length(linear[a]);
        header.direction[a] = header.spacing[a] > 0.0f ? linear[a] / header.spacing[a] : linear[a];
    }
}

struct NiftiHeader {
    VolumeHeader header;
    std::size_t dataStart = 0; // vox_offset
};

// The 348 header bytes at `bytes`.
Expected<NiftiHeader> parseNiftiHeader(const std::filesystem::path& path, const char* bytes)
{
    const std::string name = cannotRead(path);
    std::int32_t sizeofHdr;
    std::memcpy(&sizeofHdr, bytes, 4);
    const bool swap = sizeofHdr != 348;
    const HeaderView h(bytes, swap);
    if (h.i32(0) != 348) {
        return fail(name + "not a NIfTI-1 file (sizeof_hdr is not 348)");
    }
    const std::string_view magic(bytes + 344, 4);
    if (magic == std::string_view("ni1\0", 4)) {
        return fail(name + "NIfTI header/image pairs (.hdr/.img) are not supported; use a .nii file");
    }
    if (magic != std::string_view("n+1\0", 4)) {
        return fail(name + "not a NIfTI-1 file (magic is not \"n+1\")");
    }
    const int ndim = h.i16(40);
    if (ndim < 3 || ndim > 7) {
        return fail(name + "dim[0] is " + std::to_string(ndim) + "; a 3D volume is needed");
    }
    for (int d = 4; d <= ndim; ++d) {
        if (h.i16(40 + 2 * d) > 1) {
            return fail(name + "only 3D volumes are read (dimension " + std::to_string(d) + " has size " +
                        std::to_string(h.i16(40 + 2 * d)) + ")");
        }
    }
    const int datatype = h.i16(70);
    const std::optional<VoxelType> type = niftiType(datatype);
    if (!type) {
        return fail(name + "unsupported NIfTI datatype " + std::to_string(datatype));
    }
    VolumeHeader header;
    header.type = *type;
    header.bigEndian = (std::endian::native == std::endian::big) != swap;
    header.dims = {h.i16(42), h.i16(44), h.i16(46)}; // int16: within limits::kMaxVolumeAxis
    const float slope = h.f32(112);
    if (slope != 0.0f && std::isfinite(slope)) {
        header.slope = slope;
        header.intercept = h.f32(116);
    }
    const int units = bytes[123] & 7;
    const float toMm = units == 1 ? 1000.0f : units == 3 ? 0.001f : 1.0f;
    const glm::vec3 pixdim(std::fabs(h.f32(80)), std::fabs(h.f32(84)), std::fabs(h.f32(88)));
    const int qformCode = h.i16(252);
    const int sformCode = h.i16(254);
    if (sformCode > 0) {
        glm::mat3 linear;
        for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col) {
                linear[col][row] = h.f32(280 + 16 * row + 4 * col);
            }
            header.origin[row] = h.f32(280 + 16 * row + 12);
        }
        setLinear(header, linear * toMm);
        header.notes.push_back("orientation: NIfTI sform (RAS), converted to LPS");
    } else if (qformCode > 0) {
        const float b = h.f32(256), c = h.f32(260), d = h.f32(264);
        const float a = std::sqrt(std::max(0.0f, 1.0f - b * b - c * c - d * d));
        const glm::mat3 rotation(
            glm::vec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),
            glm::vec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),
            glm::vec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));
        const float qfac = h.f32(76) < 0.0f ? -1.0f : 1.0f;
        header.direction = glm::mat3(rotation[0], rotation[1], rotation[2] * qfac);
        header.spacing = pixdim * toMm;
        header.origin = glm::vec3(h.f32(268), h.f32(272), h.f32(276));
        header.notes.push_back("orientation: NIfTI qform (RAS), converted to LPS");
    } else {
        header.spacing = pixdim * toMm;
        header.notes.push_back("orientation: NIfTI has neither sform nor qform, read as LPS");
        header.orientationAssumed = true;
    }
    header.origin *= toMm;
    if (!header.orientationAssumed) {
        flipWorldAxes(header, glm::vec3(-1.0f, -1.0f, 1.0f));
    }
    const float voxOffset = h.f32(108);
    if (!(voxOffset <= float(limits::kMaxFileBytes))) {
        return fail(name + "vox_offset " + numberText(voxOffset) + " is not a position in a file");
    }
    return NiftiHeader{header, std::size_t(std::max(float(headerSize), voxOffset))};
}

} // namespace

Expected<Volume> readNifti(const std::filesystem::path& path, Progress* progress)
{
    Expected<WholeVolumeFile> file = WholeVolumeFile::open(path, headerSize);
    if (!file) {
        return Error{file.error()};
    }
    const std::string name = cannotRead(path);
    if (file->head().size() < headerSize) {
        return fail(name + "the file ends inside the 348-byte NIfTI header");
    }
    const Expected<NiftiHeader> parsed = parseNiftiHeader(path, file->head().data());
    if (!parsed) {
        return Error{parsed.error()};
    }
    const Expected<std::size_t> needed = voxelDataBytes(path, parsed->header);
    if (!needed) {
        return Error{needed.error()};
    }
    const Expected<std::string_view> bytes = file->upTo(parsed->dataStart + *needed);
    if (!bytes) {
        return Error{bytes.error()};
    }
    const std::size_t start = parsed->dataStart;
    if (start > bytes->size()) {
        return fail(name + "data ends after 0 of " + std::to_string(*needed) +
                    " bytes (vox_offset is past the end of the file)");
    }
    return volumeFromBytes(path, parsed->header, bytes->data() + start, bytes->size() - start, progress);
}

} // namespace platefit
