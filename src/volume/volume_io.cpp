// File reading, zlib inflation and text header parsing for the volume readers.
#include "volume/detail/volume_io.h"
#include "core/file_io.h"
#include "core/text_case.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <utility>

#include <sys/mman.h>

#include <zlib.h>

namespace platefit {

bool isGzip(const char* data, std::size_t size)
{
    return size >= 2 && static_cast<unsigned char>(data[0]) == 0x1f &&
           static_cast<unsigned char>(data[1]) == 0x8b;
}

Expected<std::vector<char>> inflateBytes(const std::filesystem::path& path, const char* data,
                                         std::size_t size, std::size_t wanted, bool exact)
{
    const std::string name = cannotRead(path);
    z_stream stream{};
    // 15 + 32: accept both gzip and zlib headers.
    if (inflateInit2(&stream, 15 + 32) != Z_OK) {
        return fail(name + "cannot start zlib");
    }
    // Memory grows as the data arrives: a header's size is only a claim.
    std::vector<char> out(std::min(wanted, std::max<std::size_t>(size * 4, std::size_t{1} << 20)));
    std::size_t written = 0;
    std::size_t consumed = 0;
    int status = Z_OK;
    constexpr std::size_t chunk = std::numeric_limits<uInt>::max() / 2;
    const auto feed = [&] {
        if (stream.avail_in == 0 && consumed < size) {
            const std::size_t n = std::min(chunk, size - consumed);
            stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data + consumed));
            stream.avail_in = uInt(n);
            consumed += n;
        }
    };
    const auto failure = [&](const std::string& why) -> Error {
        inflateEnd(&stream);
        return fail(name + why);
    };
    while (status != Z_STREAM_END && written < wanted) {
        if (written == out.size()) {
            out.resize(std::min(wanted, out.size() * 2));
        }
        feed();
        const std::size_t room = std::min(chunk, out.size() - written);
        stream.next_out = reinterpret_cast<Bytef*>(out.data() + written);
        stream.avail_out = uInt(room);
        status = inflate(&stream, Z_NO_FLUSH);
        written += room - stream.avail_out;
        if (status == Z_BUF_ERROR && stream.avail_in == 0 && consumed == size) {
            return failure("gzip data ends early (after " + std::to_string(written) + " inflated bytes)");
        }
        if (status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR) {
            return failure("gzip data is corrupt (" + std::string(stream.msg ? stream.msg : "unknown error") +
                           ")");
        }
    }
    if (exact && status != Z_STREAM_END) {
        // Whatever follows the wanted bytes must be the stream's end, not more data.
        char extra = 0;
        feed();
        stream.next_out = reinterpret_cast<Bytef*>(&extra);
        stream.avail_out = 1;
        status = inflate(&stream, Z_NO_FLUSH);
        if (stream.avail_out == 0) {
            return failure("gzip data inflates to more than the " + std::to_string(wanted) +
                           " bytes the header gives");
        }
        if (status != Z_STREAM_END && status != Z_OK && status != Z_BUF_ERROR) {
            return failure("gzip data is corrupt (" + std::string(stream.msg ? stream.msg : "unknown error") +
                           ")");
        }
    }
    inflateEnd(&stream);
    out.resize(written);
    return out;
}

FileBytes::FileBytes(FileBytes&& other) noexcept
    : m_owned(std::move(other.m_owned)), m_mapped(std::exchange(other.m_mapped, nullptr)),
      m_mappedSize(std::exchange(other.m_mappedSize, 0))
{
}

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept
{
    if (this != &other) {
        unmap();
        m_owned = std::move(other.m_owned);
        m_mapped = std::exchange(other.m_mapped, nullptr);
        m_mappedSize = std::exchange(other.m_mappedSize, 0);
    }
    return *this;
}

FileBytes::~FileBytes() { unmap(); }

void FileBytes::unmap()
{
    if (m_mapped) {
        munmap(const_cast<char*>(m_mapped), m_mappedSize);
        m_mapped = nullptr;
        m_mappedSize = 0;
    }
}

Expected<FileBytes> readFileBytes(const std::filesystem::path& path)
{
    Expected<InputFile> file = InputFile::open(path);
    if (!file) {
        return Error{file.error()};
    }
    const std::size_t size = std::size_t(file->size());
    if (size == 0) {
        return fail(cannotRead(path) + "the file is empty");
    }
    void* mapped = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file->fd(), 0);
    if (mapped == MAP_FAILED) {
        return fail(cannotRead(path) + "cannot map the file into memory");
    }
    return FileBytes(static_cast<const char*>(mapped), size);
}

Expected<FileBytes> inflatedPayload(const std::filesystem::path& path, const char* data, std::size_t size,
                                    std::size_t wanted)
{
    Expected<std::vector<char>> inflated = inflateBytes(path, data, size, wanted, true);
    if (!inflated) {
        return Error{inflated.error()};
    }
    return FileBytes(std::move(*inflated));
}

Expected<WholeVolumeFile> WholeVolumeFile::open(const std::filesystem::path& path, std::size_t headerLimit)
{
    Expected<FileBytes> raw = readFileBytes(path);
    if (!raw) {
        return Error{raw.error()};
    }
    WholeVolumeFile file(path, std::move(*raw));
    file.m_compressed = isGzip(file.m_raw.data(), file.m_raw.size());
    if (file.m_compressed) {
        Expected<std::vector<char>> head =
            inflateBytes(path, file.m_raw.data(), file.m_raw.size(), headerLimit, false);
        if (!head) {
            return Error{head.error()};
        }
        file.m_head = std::move(*head);
    }
    return file;
}

std::string_view WholeVolumeFile::head() const
{
    return m_compressed ? std::string_view(m_head.data(), m_head.size())
                        : std::string_view(m_raw.data(), m_raw.size());
}

Expected<std::string_view> WholeVolumeFile::upTo(std::size_t end)
{
    if (!m_compressed) {
        return std::string_view(m_raw.data(), m_raw.size());
    }
    Expected<FileBytes> inflated = inflatedPayload(m_path, m_raw.data(), m_raw.size(), end);
    if (!inflated) {
        return Error{inflated.error()};
    }
    m_inflated = std::move(*inflated);
    return std::string_view(m_inflated.data(), m_inflated.size());
}

void adviseHugePages(const void* data, std::size_t bytes)
{
    constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~(huge - 1);
    const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(huge - 1);
    if (end > begin) {
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    }
}

namespace {

std::string_view trim(std::string_view s)
{
    const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
    while (!s.empty() && space(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && space(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

} // namespace

std::vector<HeaderField> parseHeaderFields(std::string_view text, char separator)
{
    std::vector<HeaderField> fields;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        const std::string_view line = text.substr(0, end);
        text.remove_prefix(std::min(end + 1, text.size()));
        const std::size_t at = line.find(separator);
        if (at == std::string_view::npos) {
            continue;
        }
        fields.push_back({std::string(trim(line.substr(0, at))), std::string(trim(line.substr(at + 1)))});
    }
    return fields;
}

std::optional<std::string> findField(const std::vector<HeaderField>& fields, std::string_view key)
{
    const std::string wanted = lowercase(key);
    for (const HeaderField& f : fields) {
        if (lowercase(f.key) == wanted) {
            return f.value;
        }
    }
    return std::nullopt;
}

std::optional<std::vector<double>> parseNumbers(std::string_view text)
{
    std::string cleaned(text);
    for (char& c : cleaned) {
        if (c == '(' || c == ')' || c == ',' || c == '[' || c == ']') {
            c = ' ';
        }
    }
    std::vector<double> numbers;
    std::string_view rest = cleaned;
    while (true) {
        rest = trim(rest);
        if (rest.empty()) {
            return numbers;
        }
        const std::size_t end = std::min(rest.find_first_of(" \t\r\n"), rest.size());
        const std::string_view word = rest.substr(0, end);
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
        if (ec != std::errc() || ptr != word.data() + word.size()) {
            return std::nullopt;
        }
        numbers.push_back(value);
        rest.remove_prefix(end);
    }
}

} // namespace platefit
