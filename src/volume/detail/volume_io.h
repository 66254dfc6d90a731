// What the volume readers share: mapping a file, inflating a compressed payload
// to exactly the size a header needs, and picking apart the
// "key: value" / "key = value" text headers of NRRD, MetaImage and INRIMAGE;
// and the readers' header parsing that volumeFiles uses to find their data files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/expected.h"

namespace platefit {

// The bytes of a file: mapped into memory when stored plainly (a CT volume is
// hundreds of MB, so it is not copied), or inflated when gzip-compressed.
class FileBytes {
public:
    FileBytes() = default;
    explicit FileBytes(std::vector<char> owned) : m_owned(std::move(owned)) {}
    FileBytes(const char* mapped, std::size_t size) : m_mapped(mapped), m_mappedSize(size) {}
    FileBytes(FileBytes&& other) noexcept;
    FileBytes& operator=(FileBytes&& other) noexcept;
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;
    ~FileBytes();

    const char* data() const { return m_mapped ? m_mapped : m_owned.data(); }
    std::size_t size() const { return m_mapped ? m_mappedSize : m_owned.size(); }

private:
    void unmap();

    std::vector<char> m_owned;
    const char* m_mapped = nullptr;
    std::size_t m_mappedSize = 0;
};

// The bytes of a regular file of at most limits::kMaxFileBytes, as stored
// (a compressed file is inflated by its reader, which knows how much it needs).
Expected<FileBytes> readFileBytes(const std::filesystem::path& path);

// A gzip or zlib payload inflated to exactly `wanted` bytes (see inflateBytes).
Expected<FileBytes> inflatedPayload(const std::filesystem::path& path, const char* data, std::size_t size,
                                    std::size_t wanted);

// A volume file that may be gzip-compressed as a whole (NIfTI, INR): its
// header is inflated first, on its own, and the rest only once the header has
// said how much there is, to exactly that size (more is an error: a bomb).
class WholeVolumeFile {
public:
    // Reads the file and the first headerLimit bytes of its content.
    static Expected<WholeVolumeFile> open(const std::filesystem::path& path, std::size_t headerLimit);

    // The start of the content (inflated when compressed), at most headerLimit bytes.
    std::string_view head() const;
    // The content up to `end` bytes, the end of its voxels: a plain file as it
    // is (all of it), a compressed one inflated to exactly `end` bytes.
    Expected<std::string_view> upTo(std::size_t end);

private:
    WholeVolumeFile(std::filesystem::path path, FileBytes raw)
        : m_path(std::move(path)), m_raw(std::move(raw))
    {
    }

    std::filesystem::path m_path;
    FileBytes m_raw;
    bool m_compressed = false;
    std::vector<char> m_head;
    FileBytes m_inflated;
};

// Asks the kernel to back a large buffer with huge pages: filling a 300 MB volume
// page by page costs more than converting it (the call is a hint; it may do nothing).
void adviseHugePages(const void* data, std::size_t bytes);

// Inflates a gzip or zlib stream up to `wanted` bytes, allocating as the data
// arrives (so a header's claim costs nothing until the data is there). Fails
// when the stream is cut off or corrupt, and, when `exact`, when it holds more
// than `wanted` bytes (a bomb): a reader asks for exactly what its header needs.
// A stream that ends before `wanted` gives what it holds.
Expected<std::vector<char>> inflateBytes(const std::filesystem::path& path, const char* data,
                                         std::size_t size, std::size_t wanted, bool exact);

bool isGzip(const char* data, std::size_t size);

// One header field, key as written (trimmed), value trimmed.
struct HeaderField {
    std::string key;
    std::string value;
};

// Splits lines of text at the first separator; lines without it (and empty ones) are skipped.
std::vector<HeaderField> parseHeaderFields(std::string_view text, char separator);

// The value of a key, compared without regard to case.
std::optional<std::string> findField(const std::vector<HeaderField>& fields, std::string_view key);

// All numbers in a text, ignoring brackets, commas and parentheses: "(1,0,0) (0,1,0)" gives 6.
// Returns nothing when a word is not a number.
std::optional<std::vector<double>> parseNumbers(std::string_view text);

// A volume file with a text header (NRRD, MetaImage), as its reader splits it:
// the bytes, the header's fields, where data inside the file starts, and the
// detached data file the header names instead (beside the header unless absolute).
struct HeaderedFile {
    FileBytes bytes;
    std::vector<HeaderField> fields;
    std::size_t dataStart = 0;
    std::optional<std::filesystem::path> dataFile;
};

// The readers' own header parsing, shared with volumeFiles so that it finds the
// data file exactly as reading does.
Expected<HeaderedFile> openNrrd(const std::filesystem::path& path);
Expected<HeaderedFile> openMetaImage(const std::filesystem::path& path);
// The files of a series' folder that the DICOM reader scans (a slice file stands for its folder).
Expected<std::vector<std::filesystem::path>> dicomSeriesFiles(const std::filesystem::path& folder);

} // namespace platefit
