// NRRD (.nrrd with attached data, .nhdr with a detached data file): raw and
// gzip encodings, space directions and origin (or plain spacings), and the
// `space` they are given in, turned to LPS.
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/file_io.h"
#include "core/limits.h"
#include "core/text_case.h"
#include "volume/detail/volume_io.h"
#include "volume/volume.h"

namespace platefit {

namespace {

std::optional<VoxelType> nrrdType(const std::string& text)
{
    const std::string t = lowercase(text);
    if (t == "signed char" || t == "int8" || t == "int8_t") {
        return VoxelType::Int8;
    }
    if (t == "uchar" || t == "unsigned char" || t == "uint8" || t == "uint8_t") {
        return VoxelType::UInt8;
    }
    if (t == "short" || t == "short int" || t == "signed short" || t == "signed short int" || t == "int16" ||
        t == "int16_t") {
        return VoxelType::Int16;
    }
    if (t == "ushort" || t == "unsigned short" || t == "unsigned short int" || t == "uint16" ||
        t == "uint16_t") {
        return VoxelType::UInt16;
    }
    if (t == "int" || t == "signed int" || t == "int32" || t == "int32_t") {
        return VoxelType::Int32;
    }
    if (t == "uint" || t == "unsigned int" || t == "uint32" || t == "uint32_t") {
        return VoxelType::UInt32;
    }
    if (t == "float") {
        return VoxelType::Float32;
    }
    if (t == "double") {
        return VoxelType::Float64;
    }
    return std::nullopt;
}

// Skips `lines` newline-terminated lines at the start of the data.
std::size_t skipLines(const FileBytes& data, long lines)
{
    std::size_t at = 0;
    for (long l = 0; l < lines && at < data.size(); ++l) {
        while (at < data.size() && data.data()[at] != '\n') {
            ++at;
        }
        ++at;
    }
    return std::min(at, data.size());
}

// The detached data file the header names: absolute, or relative to the header's folder.
Expected<std::optional<std::filesystem::path>> detachedData(const std::filesystem::path& path,
                                                            const std::vector<HeaderField>& fields)
{
    std::optional<std::string> dataFile = findField(fields, "data file");
    if (!dataFile) {
        dataFile = findField(fields, "datafile");
    }
    if (!dataFile) {
        return std::optional<std::filesystem::path>();
    }
    if (*dataFile == "LIST") {
        return fail(cannotRead(path) + "data file lists are not supported");
    }
    const std::filesystem::path named(*dataFile);
    return std::optional(named.is_absolute() ? named : path.parent_path() / named);
}

// The spaces of the NRRD format that a CT volume can be read from, and how each
// becomes LPS. scanner-xyz (ACR/NEMA 2.0's scanner frame) holds the numbers of
// DICOM's patient frame in DICOM-derived files; 3D-right-handed names no anatomy
// at all. Both are read as LPS, which keeps their handedness, and the note says
// it was assumed.
struct NrrdSpace {
    const char* name;         // as the format spells it
    const char* abbreviation; // the format's short name, or empty
    glm::vec3 toLps;          // signs that flip its axes into LPS
    bool assumed;             // no patient frame: read as LPS
    const char* how;          // the end of the note
};

constexpr NrrdSpace nrrdSpaces[] = {
    {"left-posterior-superior", "LPS", {1, 1, 1}, false, " (LPS), used as it is"},
    {"right-anterior-superior", "RAS", {-1, -1, 1}, false, " (RAS), converted to LPS"},
    {"left-anterior-superior", "LAS", {1, -1, 1}, false, " (LAS), converted to LPS"},
    {"scanner-xyz", "", {1, 1, 1}, true, " read as LPS, as DICOM-derived scanner coordinates are"},
    {"3D-right-handed", "", {1, 1, 1}, true, " names no anatomy, read as LPS"},
};

bool names(const NrrdSpace& space, const std::string& lowered)
{
    return lowered == lowercase(space.name) ||
           (*space.abbreviation && lowered == lowercase(space.abbreviation));
}

// Turns the header's world into LPS as its `space` field says, and notes how.
Status placeInLps(const std::filesystem::path& path, const std::optional<std::string>& space,
                  VolumeHeader& header)
{
    if (!space) {
        header.notes.push_back("orientation: NRRD has no space field, read as LPS");
        header.orientationAssumed = true;
        return Done{};
    }
    const std::string lowered = lowercase(*space);
    for (const NrrdSpace& known : nrrdSpaces) {
        if (names(known, lowered)) {
            flipWorldAxes(header, known.toLps);
            header.orientationAssumed = known.assumed;
            header.notes.push_back(std::string("orientation: NRRD space ") + known.name + known.how);
            return Done{};
        }
    }
    std::string known;
    for (const NrrdSpace& s : nrrdSpaces) {
        known += std::string(known.empty() ? "" : ", ") + s.name +
                 (*s.abbreviation ? std::string(" (") + s.abbreviation + ")" : std::string());
    }
    const std::string why =
        lowered == "3d-left-handed"
            ? "a left-handed frame without anatomy; read as LPS it would mirror the patient"
            : "not a 3D space platefit can place in LPS";
    return fail(cannotRead(path) + "NRRD space '" + *space + "' is " + why + " (spaces read: " + known + ")");
}

} // namespace

Expected<HeaderedFile> openNrrd(const std::filesystem::path& path)
{
    Expected<FileBytes> file = readFileBytes(path);
    if (!file) {
        return fail(file.error());
    }
    HeaderedFile nrrd{std::move(*file), {}, 0, std::nullopt};
    const FileBytes& bytes = nrrd.bytes;
    if (bytes.size() < 8 || std::string_view(bytes.data(), 7) != "NRRD000") {
        return fail(cannotRead(path) + "not a NRRD file (it does not start with \"NRRD000\")");
    }
    std::string_view text(bytes.data(), bytes.size());
    // The header ends at the first empty line ("\n\n", or "\r\n\r\n" from Windows).
    std::size_t headerEnd = std::min(text.find("\n\n"), text.size());
    nrrd.dataStart = std::min(headerEnd + 2, text.size());
    if (const std::size_t crlf = text.substr(0, headerEnd).find("\r\n\r"); crlf != std::string_view::npos) {
        headerEnd = crlf;
        nrrd.dataStart = crlf + 4;
    }
    if (headerEnd > limits::kMaxVolumeHeaderBytes) {
        return fail(cannotRead(path) + "the header does not end (with an empty line) within its first " +
                    std::to_string(limits::kMaxVolumeHeaderBytes) + " bytes");
    }
    nrrd.fields = parseHeaderFields(text.substr(0, headerEnd), ':');
    Expected<std::optional<std::filesystem::path>> dataFile = detachedData(path, nrrd.fields);
    if (!dataFile) {
        return fail(dataFile.error());
    }
    nrrd.dataFile = std::move(*dataFile);
    return nrrd;
}

Expected<Volume> readNrrd(const std::filesystem::path& path, Progress* progress)
{
    Expected<HeaderedFile> file = openNrrd(path);
    if (!file) {
        return fail(file.error());
    }
    const std::string name = cannotRead(path);
    const auto field = [&](std::string_view key) { return findField(file->fields, key); };
    // A skip count: absent is 0; -1 (data at the end) and up to the largest file read.
    const auto skip = [&](std::string_view key) -> Expected<long long> {
        const std::optional<std::vector<double>> n = parseNumbers(field(key).value_or("0"));
        const double value = n && n->size() == 1 ? (*n)[0] : 0.5;
        if (!(value >= -1.0 && value <= double(limits::kMaxFileBytes)) || value != std::floor(value)) {
            return fail(name + "'" + std::string(key) + "' must be -1 or a whole number of at most " +
                        std::to_string(limits::kMaxFileBytes));
        }
        return static_cast<long long>(value);
    };

    VolumeHeader header;
    const std::optional<std::string> typeText = field("type");
    const std::optional<std::string> dimension = field("dimension");
    const std::optional<std::string> sizesText = field("sizes");
    const std::optional<std::string> encodingText = field("encoding");
    for (const auto& [key, value] : {std::pair{"type", &typeText}, std::pair{"dimension", &dimension},
                                     std::pair{"sizes", &sizesText}, std::pair{"encoding", &encodingText}}) {
        if (!*value) {
            return fail(name + "the header has no '" + key + "' field");
        }
    }
    const std::optional<VoxelType> type = nrrdType(*typeText);
    if (!type) {
        return fail(name + "unsupported voxel type '" + *typeText + "'");
    }
    header.type = *type;
    if (*dimension != "3") {
        return fail(name + "only 3-dimensional NRRD volumes are supported (dimension: " + *dimension + ")");
    }
    const std::optional<std::vector<double>> sizes = parseNumbers(*sizesText);
    if (!sizes || sizes->size() != 3) {
        return fail(name + "'sizes' must give three numbers");
    }
    for (int a = 0; a < 3; ++a) {
        const Expected<int> size = volumeAxis(path, "'sizes'", (*sizes)[std::size_t(a)]);
        if (!size) {
            return Error{size.error()};
        }
        header.dims[a] = *size;
    }
    const std::string encoding = lowercase(*encodingText);
    const bool gzip = encoding == "gzip" || encoding == "gz";
    if (!gzip && encoding != "raw") {
        return fail(name + "unsupported encoding '" + *encodingText + "' (raw and gzip are read)");
    }
    header.bigEndian = lowercase(field("endian").value_or("little")) == "big";

    if (const std::optional<std::string> directions = field("space directions")) {
        const std::optional<std::vector<double>> d = parseNumbers(*directions);
        if (!d || d->size() != 9) {
            return fail(name + "'space directions' must give three 3-vectors");
        }
        for (int a = 0; a < 3; ++a) {
            const glm::vec3 axis((*d)[3 * a], (*d)[3 * a + 1], (*d)[3 * a + 2]);
            header.spacing[a] = glm::length(axis);
            header.direction[a] = header.spacing[a] > 0.0f ? axis / header.spacing[a] : axis;
        }
    } else if (const std::optional<std::string> spacings = field("spacings")) {
        const std::optional<std::vector<double>> s = parseNumbers(*spacings);
        if (!s || s->size() != 3) {
            return fail(name + "'spacings' must give three numbers");
        }
        header.spacing = {float((*s)[0]), float((*s)[1]), float((*s)[2])};
    }
    if (const std::optional<std::string> originText = field("space origin")) {
        const std::optional<std::vector<double>> o = parseNumbers(*originText);
        if (!o || o->size() != 3) {
            return fail(name + "'space origin' must give three numbers");
        }
        header.origin = {float((*o)[0]), float((*o)[1]), float((*o)[2])};
    }
    if (const Status placed = placeInLps(path, field("space"), header); !placed) {
        return fail(placed.error());
    }

    const Expected<std::size_t> needed = voxelDataBytes(path, header);
    const Expected<long long> lineSkip = skip("line skip");
    const Expected<long long> byteSkip = skip("byte skip");
    if (!needed || !lineSkip || !byteSkip) {
        return Error{!needed ? needed.error() : !lineSkip ? lineSkip.error() : byteSkip.error()};
    }

    FileBytes detached;
    const FileBytes* payload = &file->bytes;
    std::size_t start = file->dataStart;
    std::filesystem::path dataPath = path;
    if (file->dataFile) {
        dataPath = *file->dataFile;
        Expected<FileBytes> data = readFileBytes(dataPath);
        if (!data) {
            return fail(name + "its data file: " + data.error());
        }
        detached = std::move(*data);
        payload = &detached;
        start = skipLines(detached, long(std::max(0LL, *lineSkip)));
    }
    FileBytes inflated;
    // A detached data file may be gzip-compressed whatever the encoding says.
    if (gzip || (payload == &detached && isGzip(payload->data() + start, payload->size() - start))) {
        // The byte skip counts inflated bytes: inflate just the skip and the voxels.
        const std::size_t wanted = std::size_t(std::max(0LL, *byteSkip)) + *needed;
        Expected<FileBytes> data =
            inflatedPayload(dataPath, payload->data() + start, payload->size() - start, wanted);
        if (!data) {
            return fail(dataPath == path ? data.error() : name + "its data file: " + data.error());
        }
        inflated = std::move(*data);
        payload = &inflated;
        start = 0;
    }
    if (*byteSkip == -1) {
        start = payload->size() >= *needed ? payload->size() - *needed : start;
    } else {
        start = std::min(payload->size(), start + std::size_t(*byteSkip));
    }
    return volumeFromBytes(path, header, payload->data() + start, payload->size() - start, progress);
}

} // namespace platefit
