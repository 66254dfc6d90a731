// INRIMAGE-4 (.inr, .inr.gz): a text header of 256-byte blocks (XDIM/YDIM/ZDIM,
// VX/VY/VZ, TYPE, PIXSIZE, CPU for the byte order) followed by the voxels. The
// format has no orientation: its grid is read as LPS, and the volume says so.
#include <optional>

#include "core/file_io.h"
#include "core/limits.h"
#include "core/number_text.h"
#include "core/text_case.h"
#include "volume/detail/volume_io.h"
#include "volume/volume.h"

namespace platefit {

namespace {

std::optional<VoxelType> inrType(const std::string& type, int bits)
{
    const std::string t = lowercase(type);
    if (t == "float") {
        return bits == 32   ? std::optional(VoxelType::Float32)
               : bits == 64 ? std::optional(VoxelType::Float64)
                            : std::nullopt;
    }
    const bool isSigned = t == "signed fixed";
    if (!isSigned && t != "unsigned fixed") {
        return std::nullopt;
    }
    switch (bits) {
    case 8: return isSigned ? VoxelType::Int8 : VoxelType::UInt8;
    case 16: return isSigned ? VoxelType::Int16 : VoxelType::UInt16;
    case 32: return isSigned ? VoxelType::Int32 : VoxelType::UInt32;
    default: return std::nullopt;
    }
}

struct InrHeader {
    VolumeHeader header;
    std::size_t headerBytes = 0; // where the voxels start
};

// The header at the start of text (the file, or the start of its inflated bytes).
Expected<InrHeader> parseInrHeader(const std::filesystem::path& path, std::string_view text)
{
    const std::string name = cannotRead(path);
    if (!text.starts_with("#INRIMAGE-4#{")) {
        return fail(name + "not an INRIMAGE-4 file (it does not start with \"#INRIMAGE-4#{\")");
    }
    const std::size_t close = text.substr(0, limits::kMaxVolumeHeaderBytes).find("##}");
    if (close == std::string_view::npos) {
        return fail(name + "the header never ends (no \"##}\" in its first " +
                    std::to_string(limits::kMaxVolumeHeaderBytes) + " bytes)");
    }
    // The header is padded to a whole number of 256-byte blocks.
    const std::size_t headerBytes = (close + 4 + 255) / 256 * 256;
    const std::vector<HeaderField> fields = parseHeaderFields(text.substr(0, close), '=');
    const auto number = [&](std::string_view key) -> std::optional<double> {
        const std::optional<std::string> value = findField(fields, key);
        if (!value) {
            return std::nullopt;
        }
        const std::optional<std::vector<double>> n = parseNumbers(value->substr(0, value->find(' ')));
        return n && n->size() == 1 ? std::optional((*n)[0]) : std::nullopt;
    };
    VolumeHeader header;
    for (int a = 0; a < 3; ++a) {
        const std::string key = std::string(1, char('X' + a)) + "DIM";
        const std::optional<double> dim = number(key);
        if (!dim) {
            return fail(name + "the header has no '" + key + "' field");
        }
        const Expected<int> size = volumeAxis(path, "'" + key + "'", *dim);
        if (!size) {
            return Error{size.error()};
        }
        header.dims[a] = *size;
        header.spacing[a] = float(number(std::string("V") + char('X' + a)).value_or(1.0));
        header.origin[a] = float(number(std::string(1, char('X' + a)) + "O")
                                     .value_or(number(std::string("T") + char('X' + a)).value_or(0.0)));
    }
    if (number("VDIM").value_or(1.0) != 1.0) {
        return fail(name + "only scalar images are read (VDIM is not 1)");
    }
    const std::optional<std::string> type = findField(fields, "TYPE");
    const std::optional<double> bits = number("PIXSIZE");
    if (!type) {
        return fail(name + "the header has no 'TYPE' field");
    }
    if (!bits) {
        return fail(name + "the header has no 'PIXSIZE' field");
    }
    const std::optional<VoxelType> voxelType =
        *bits >= 1.0 && *bits <= 64.0 ? inrType(*type, int(*bits)) : std::nullopt;
    if (!voxelType) {
        return fail(name + "unsupported voxel type '" + *type + "' of " + numberText(*bits) + " bits");
    }
    header.type = *voxelType;
    header.notes.push_back("orientation: INR has none, read as LPS");
    header.orientationAssumed = true;
    const std::string cpu = lowercase(findField(fields, "CPU").value_or("decm"));
    if (cpu == "sun" || cpu == "sgi") {
        header.bigEndian = true;
    } else if (cpu != "decm" && cpu != "alpha" && cpu != "pc") {
        return fail(name + "unknown CPU '" + cpu + "' (byte order)");
    }
    return InrHeader{header, headerBytes};
}

} // namespace

Expected<Volume> readInr(const std::filesystem::path& path, Progress* progress)
{
    Expected<WholeVolumeFile> file = WholeVolumeFile::open(path, limits::kMaxVolumeHeaderBytes);
    if (!file) {
        return Error{file.error()};
    }
    const Expected<InrHeader> parsed = parseInrHeader(path, file->head());
    if (!parsed) {
        return Error{parsed.error()};
    }
    const Expected<std::size_t> needed = voxelDataBytes(path, parsed->header);
    if (!needed) {
        return Error{needed.error()};
    }
    const Expected<std::string_view> bytes = file->upTo(parsed->headerBytes + *needed);
    if (!bytes) {
        return Error{bytes.error()};
    }
    const std::size_t start = std::min(parsed->headerBytes, bytes->size());
    return volumeFromBytes(path, parsed->header, bytes->data() + start, bytes->size() - start, progress);
}

} // namespace platefit
