// Whole-file reads and crash-safe (temporary file + rename) writes.
#include "geometry/file_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

#include <unistd.h>

namespace platefit {

namespace {

struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
};
using FileHandle = std::unique_ptr<std::FILE, FileCloser>;

Error readError(const std::filesystem::path& path, const std::string& reason)
{
    return fail(cannotRead(path) + reason);
}

Error writeError(const std::filesystem::path& path, const std::string& reason)
{
    return fail("cannot write " + quotedPath(path) + ": " + reason);
}

} // namespace

std::string quotedPath(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::string cannotRead(const std::filesystem::path& path) { return "cannot read " + quotedPath(path) + ": "; }

Expected<std::string> readWholeFile(const std::filesystem::path& path)
{
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) {
        return readError(path, "no such file");
    }
    if (std::filesystem::is_directory(status)) {
        return readError(path, "it is a directory, not a file");
    }
    FileHandle file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        return readError(path, std::strerror(errno));
    }
    std::string bytes;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec) {
        bytes.resize(static_cast<std::size_t>(size));
    }
    // Read in one go; grow only if the file holds more than its reported size
    // (it grew, or is not a regular file: a pipe reports no size).
    std::size_t used = std::fread(bytes.data(), 1, bytes.size(), file.get());
    while (used == bytes.size()) {
        const int more = std::fgetc(file.get());
        if (more == EOF) {
            break;
        }
        bytes.resize(std::max<std::size_t>(bytes.size() * 2, 4096));
        bytes[used++] = static_cast<char>(more);
        used += std::fread(bytes.data() + used, 1, bytes.size() - used, file.get());
    }
    if (std::ferror(file.get())) {
        return readError(path, std::strerror(errno));
    }
    bytes.resize(used);
    return bytes;
}

Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes)
{
    if (path.filename().empty()) {
        return writeError(path, "the path names no file");
    }
    std::filesystem::path temporary = path;
    temporary += ".partial";
    FileHandle file(std::fopen(temporary.c_str(), "wb"));
    if (!file) {
        return writeError(path, std::strerror(errno));
    }
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file.get()) == bytes.size() &&
                         std::fflush(file.get()) == 0 && ::fsync(::fileno(file.get())) == 0;
    const int writeErrno = errno;
    const bool closed = std::fclose(file.release()) == 0;
    std::error_code ec;
    if (!written || !closed) {
        std::filesystem::remove(temporary, ec);
        return writeError(path, std::strerror(written ? errno : writeErrno));
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(temporary, ec);
        return writeError(path, reason);
    }
    return Done{};
}

} // namespace platefit
