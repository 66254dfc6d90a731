// MetaImage (.mhd with a separate raw file, .mha with the data inline): DimSize,
// ElementSpacing, Offset, TransformMatrix (each row the world direction of one
// axis, as ITK writes it), byte order, zlib-compressed data. Offset and
// TransformMatrix are in ITK's world, LPS, so they are used as they are; the
// AnatomicalOrientation code only says the same again and is checked against them.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <string_view>

#include "core/file_io.h"
#include "core/limits.h"
#include "core/text_case.h"
#include "volume/detail/volume_io.h"
#include "volume/volume.h"

namespace platefit {

namespace {

std::optional<VoxelType> metaType(const std::string& text)
{
    const std::string t = lowercase(text);
    if (t == "met_char") {
        return VoxelType::Int8;
    }
    if (t == "met_uchar") {
        return VoxelType::UInt8;
    }
    if (t == "met_short") {
        return VoxelType::Int16;
    }
    if (t == "met_ushort") {
        return VoxelType::UInt16;
    }
    if (t == "met_int") {
        return VoxelType::Int32;
    }
    if (t == "met_uint") {
        return VoxelType::UInt32;
    }
    if (t == "met_float") {
        return VoxelType::Float32;
    }
    if (t == "met_double") {
        return VoxelType::Float64;
    }
    return std::nullopt;
}

bool isTrue(const std::optional<std::string>& value)
{
    const std::string v = lowercase(value.value_or("false"));
    return v == "true" || v == "1";
}

// MetaImage's AnatomicalOrientation names the side each axis comes from (ITK
// writes RAI for axes along +x, +y, +z of LPS): an axis along +x, +y or +z of
// LPS is R, A or I, one along -x, -y or -z is L, P or S.
constexpr std::string_view fromPlus = "RAI";
constexpr std::string_view fromMinus = "LPS";

bool isSide(char letter)
{
    return fromPlus.find(letter) != std::string_view::npos ||
           fromMinus.find(letter) != std::string_view::npos;
}

// R and L, A and P, I and S.
char oppositeSide(char letter)
{
    const std::size_t plus = fromPlus.find(letter);
    return plus != std::string_view::npos ? fromMinus[plus] : fromPlus[fromMinus.find(letter)];
}

// Whether a letter fits an axis: it names (one of) the axis' largest components
// with the right sign, so an axis at 45 degrees fits either of its two letters.
bool letterFits(char letter, glm::vec3 d)
{
    const std::size_t plus = fromPlus.find(letter);
    const int c = int(plus != std::string_view::npos ? plus : fromMinus.find(letter));
    const float along = plus != std::string_view::npos ? d[c] : -d[c];
    const float largest = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    return along >= largest * (1.0f - 1e-3f);
}

// The code the axes' directions make: each axis by its largest component.
std::string orientationCode(const glm::mat3& direction)
{
    std::string code;
    for (int a = 0; a < 3; ++a) {
        for (char letter : std::string_view("RLAPIS")) {
            if (letterFits(letter, direction[a])) {
                code += letter;
                break;
            }
        }
    }
    return code;
}

bool codeFits(const std::string& code, const glm::mat3& direction)
{
    for (int a = 0; a < 3; ++a) {
        if (!letterFits(code[std::size_t(a)], direction[a])) {
            return false;
        }
    }
    return true;
}

// A warning when the AnatomicalOrientation code disagrees with the TransformMatrix
// (or is no code at all); nothing when it agrees or is absent or unknown ("???").
std::optional<std::string> orientationDisagreement(const std::optional<std::string>& given,
                                                   const glm::mat3& direction)
{
    if (!given || given->empty() || *given == "???") {
        return std::nullopt;
    }
    std::string code = *given;
    std::transform(code.begin(), code.end(), code.begin(),
                   [](unsigned char c) { return char(std::toupper(c)); });
    const bool valid = code.size() == 3 && std::all_of(code.begin(), code.end(), isSide);
    const std::string used = "; the TransformMatrix was used";
    if (!valid) {
        return "AnatomicalOrientation '" + *given + "' is not three of R/L, A/P, I/S" + used;
    }
    if (codeFits(code, direction)) {
        return std::nullopt;
    }
    std::string warning = "AnatomicalOrientation " + *given +
                          " disagrees with the TransformMatrix, which makes it " +
                          orientationCode(direction) + " (MetaImage names the side each axis comes from)";
    std::string reversed = code;
    std::transform(code.begin(), code.end(), reversed.begin(), oppositeSide);
    if (codeFits(reversed, direction)) {
        warning += "; " + *given + " names the sides the axes point to instead";
    }
    return warning + used;
}

} // namespace

Expected<HeaderedFile> openMetaImage(const std::filesystem::path& path)
{
    Expected<FileBytes> file = readFileBytes(path);
    if (!file) {
        return fail(file.error());
    }
    const std::string name = cannotRead(path);
    HeaderedFile meta{std::move(*file), {}, 0, std::nullopt};
    const std::string_view text(meta.bytes.data(), meta.bytes.size());
    // The header ends with the ElementDataFile line; inline data follows it.
    const std::size_t dataKey =
        lowercase(text.substr(0, std::min<std::size_t>(text.size(), 65536))).find("elementdatafile");
    if (dataKey == std::string::npos) {
        if (lowercase(text.substr(0, 64)).find("objecttype") == std::string::npos &&
            lowercase(text.substr(0, 64)).find("ndims") == std::string::npos) {
            return fail(name + "not a MetaImage file (no ObjectType or NDims at the start)");
        }
        return fail(name + "the header has no 'ElementDataFile' field");
    }
    const std::size_t lineEnd = std::min(text.find('\n', dataKey), text.size());
    meta.fields = parseHeaderFields(text.substr(0, lineEnd), '=');
    meta.dataStart = std::min(lineEnd + 1, text.size());
    if (!findField(meta.fields, "NDims") && !findField(meta.fields, "ObjectType")) {
        return fail(name + "not a MetaImage file (no ObjectType or NDims)");
    }
    // LOCAL: the data follows the header in this file.
    const std::string dataFile = findField(meta.fields, "ElementDataFile").value_or("LOCAL");
    if (lowercase(dataFile) != "local") {
        meta.dataFile = path.parent_path() / dataFile;
    }
    return meta;
}

Expected<Volume> readMetaImage(const std::filesystem::path& path, Progress* progress)
{
    Expected<HeaderedFile> file = openMetaImage(path);
    if (!file) {
        return fail(file.error());
    }
    const auto field = [&](std::string_view key) { return findField(file->fields, key); };
    const std::string name = cannotRead(path);
    if (field("NDims").value_or("3") != "3") {
        return fail(name + "only 3-dimensional images are read (NDims = " + *field("NDims") + ")");
    }
    if (field("ElementNumberOfChannels").value_or("1") != "1") {
        return fail(name + "only single-channel images are read");
    }
    const std::optional<std::string> dimText = field("DimSize");
    const std::optional<std::string> typeText = field("ElementType");
    if (!dimText) {
        return fail(name + "the header has no 'DimSize' field");
    }
    if (!typeText) {
        return fail(name + "the header has no 'ElementType' field");
    }
    VolumeHeader header;
    const std::optional<VoxelType> type = metaType(*typeText);
    if (!type) {
        return fail(name + "unsupported voxel type '" + *typeText + "'");
    }
    header.type = *type;
    const std::optional<std::vector<double>> dims = parseNumbers(*dimText);
    if (!dims || dims->size() != 3) {
        return fail(name + "'DimSize' must give three numbers");
    }
    for (int a = 0; a < 3; ++a) {
        const Expected<int> size = volumeAxis(path, "'DimSize'", (*dims)[std::size_t(a)]);
        if (!size) {
            return Error{size.error()};
        }
        header.dims[a] = *size;
    }
    const auto vec3Field = [&](std::initializer_list<std::string_view> keys,
                               int count) -> std::optional<std::vector<double>> {
        for (std::string_view key : keys) {
            if (const std::optional<std::string> value = field(key)) {
                std::optional<std::vector<double>> n = parseNumbers(*value);
                if (n && int(n->size()) == count) {
                    return n;
                }
            }
        }
        return std::nullopt;
    };
    if (const auto s = vec3Field({"ElementSpacing", "ElementSize"}, 3)) {
        header.spacing = {float((*s)[0]), float((*s)[1]), float((*s)[2])};
    }
    if (const auto o = vec3Field({"Offset", "Position", "Origin"}, 3)) {
        header.origin = {float((*o)[0]), float((*o)[1]), float((*o)[2])};
    }
    if (const auto m = vec3Field({"TransformMatrix", "Rotation", "Orientation"}, 9)) {
        for (int a = 0; a < 3; ++a) {
            header.direction[a] = glm::vec3((*m)[3 * a], (*m)[3 * a + 1], (*m)[3 * a + 2]);
        }
    }
    header.notes.push_back(
        "orientation: MetaImage TransformMatrix and Offset (LPS, as ITK writes them), used as "
        "they are");
    if (std::optional<std::string> warning =
            orientationDisagreement(field("AnatomicalOrientation"), header.direction)) {
        header.warnings.push_back(std::move(*warning));
    }
    header.bigEndian = isTrue(field("ElementByteOrderMSB")) || isTrue(field("BinaryDataByteOrderMSB"));
    const bool compressed = isTrue(field("CompressedData"));

    const Expected<std::size_t> needed = voxelDataBytes(path, header);
    if (!needed) {
        return Error{needed.error()};
    }
    // HeaderSize: bytes to skip before the voxels; -1 puts them at the end of the data.
    std::optional<double> headerSize;
    if (const auto skip = vec3Field({"HeaderSize"}, 1)) {
        headerSize = (*skip)[0];
        if (!(*headerSize >= -1.0 && *headerSize <= double(limits::kMaxFileBytes)) ||
            *headerSize != std::floor(*headerSize)) {
            return fail(name + "'HeaderSize' must be -1 or a whole number of at most " +
                        std::to_string(limits::kMaxFileBytes));
        }
    }

    FileBytes detached;
    const char* data = file->bytes.data() + file->dataStart;
    std::size_t available = file->bytes.size() - file->dataStart;
    std::filesystem::path dataPath = path;
    if (file->dataFile) {
        dataPath = *file->dataFile;
        Expected<FileBytes> read = readFileBytes(dataPath);
        if (!read) {
            return fail(name + "its data file: " + read.error());
        }
        detached = std::move(*read);
        data = detached.data();
        available = detached.size();
    }
    // Compressed data is zlib (or a gzip data file): inflated to just what is needed.
    FileBytes inflated;
    if (compressed || (file->dataFile && isGzip(data, available))) {
        const std::size_t skipped = headerSize && *headerSize > 0 ? std::size_t(*headerSize) : 0;
        Expected<FileBytes> out = inflatedPayload(dataPath, data, available, skipped + *needed);
        if (!out) {
            return fail(dataPath == path ? out.error() : name + "its data file: " + out.error());
        }
        inflated = std::move(*out);
        data = inflated.data();
        available = inflated.size();
    }
    if (headerSize) {
        const std::size_t offset = *headerSize < 0 ? (available >= *needed ? available - *needed : 0)
                                                   : std::min(available, std::size_t(*headerSize));
        data += offset;
        available -= offset;
    }
    return volumeFromBytes(path, header, data, available, progress);
}

} // namespace platefit
