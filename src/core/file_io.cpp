// Regular-file reads and crash-safe (mkstemp + fsync + rename) writes.
#include "core/file_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace platefit {

namespace {

// A file shorter than this is flushed only by commit().
constexpr std::uint64_t kBackgroundFlushBytes = std::uint64_t{8} << 20;

Error readError(const std::filesystem::path& path, const std::string& reason)
{
    return fail(cannotRead(path) + reason);
}

Error writeError(const std::filesystem::path& path, const std::string& reason)
{
    return fail("cannot write " + quotedPath(path) + ": " + reason);
}

std::string fileKind(mode_t mode)
{
    return S_ISDIR(mode)                    ? "it is a directory, not a file"
           : S_ISFIFO(mode)                 ? "it is a FIFO (named pipe), not a regular file"
           : S_ISCHR(mode) || S_ISBLK(mode) ? "it is a device, not a regular file"
           : S_ISSOCK(mode)                 ? "it is a socket, not a regular file"
                                            : "it is not a regular file";
}

std::string tooLarge(std::uint64_t size, std::uint64_t maxBytes)
{
    return "the file has " + std::to_string(size) + " bytes, more than the " + std::to_string(maxBytes) +
           " platefit reads";
}

// The permissions a new file gets from open(): 0666 less the umask. The umask
// is read from /proc rather than set and restored, which would race with
// other threads creating files.
mode_t newFileMode()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("Umask:", 0) == 0) {
            return mode_t(0666) & ~mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
        }
    }
    return 0644;
}

} // namespace

std::string quotedPath(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

std::string cannotRead(const std::filesystem::path& path) { return "cannot read " + quotedPath(path) + ": "; }

Expected<InputFile> InputFile::open(const std::filesystem::path& path, std::uint64_t maxBytes)
{
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
        return readError(path, errno == ENOENT ? "no such file" : std::strerror(errno));
    }
    if (!S_ISREG(info.st_mode)) {
        return readError(path, fileKind(info.st_mode));
    }
    // O_NONBLOCK: should the path become a FIFO after the stat, open returns at once.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        return readError(path, std::strerror(errno));
    }
    InputFile file(fd, 0);
    if (::fstat(fd, &info) != 0) {
        return readError(path, std::strerror(errno));
    }
    if (!S_ISREG(info.st_mode)) {
        return readError(path, fileKind(info.st_mode));
    }
    file.m_size = std::uint64_t(info.st_size);
    if (file.m_size > maxBytes) {
        return readError(path, tooLarge(file.m_size, maxBytes));
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return file;
}

InputFile::InputFile(InputFile&& other) noexcept : m_fd(std::exchange(other.m_fd, -1)), m_size(other.m_size)
{
}

InputFile& InputFile::operator=(InputFile&& other) noexcept
{
    if (this != &other) {
        if (m_fd >= 0) {
            ::close(m_fd);
        }
        m_fd = std::exchange(other.m_fd, -1);
        m_size = other.m_size;
    }
    return *this;
}

InputFile::~InputFile()
{
    if (m_fd >= 0) {
        ::close(m_fd);
    }
}

namespace {

// readSome(to, n) until `bytes` have come (again when a signal interrupts it);
// false when the file ends first or reading fails.
template <class ReadSome> bool readFully(char* out, std::size_t bytes, const ReadSome& readSome)
{
    while (bytes > 0) {
        const ssize_t got = readSome(out, bytes);
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            return false;
        }
        out += got;
        bytes -= std::size_t(got);
    }
    return true;
}

} // namespace

bool InputFile::read(char* out, std::size_t bytes)
{
    return readFully(out, bytes, [this](char* to, std::size_t count) { return ::read(m_fd, to, count); });
}

bool InputFile::readAt(char* out, std::size_t bytes, std::uint64_t offset) const
{
    return readFully(out, bytes, [this, &offset](char* to, std::size_t count) {
        const ssize_t got = ::pread(m_fd, to, count, off_t(offset));
        offset += got > 0 ? std::uint64_t(got) : 0;
        return got;
    });
}

Expected<std::string> readWholeFile(const std::filesystem::path& path, std::uint64_t maxBytes)
{
    Expected<InputFile> file = InputFile::open(path, maxBytes);
    if (!file) {
        return Error{file.error()};
    }
    // The size fstat gave: bytes the file gains while it is read are not read.
    std::string bytes(std::size_t(file->size()), '\0');
    errno = 0;
    if (!file->read(bytes.data(), bytes.size())) {
        return readError(path, errno != 0 ? std::strerror(errno) : "the file shrank while it was read");
    }
    return bytes;
}

Expected<AtomicFileWriter> AtomicFileWriter::create(const std::filesystem::path& path)
{
    if (path.filename().empty()) {
        return writeError(path, "the path names no file");
    }
    struct stat info {};
    mode_t mode = 0;
    if (::stat(path.c_str(), &info) == 0) {
        if (!S_ISREG(info.st_mode)) {
            return writeError(path, fileKind(info.st_mode) + "; platefit replaces only regular files");
        }
        mode = info.st_mode & 07777;
    } else {
        mode = newFileMode();
    }
    // In the target's folder, so that the rename stays on one file system.
    std::filesystem::path temporary = path;
    temporary += ".partial-XXXXXX";
    std::string name = temporary.string();
    const int fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0) {
        return writeError(path, std::strerror(errno));
    }
    AtomicFileWriter writer(path, name, fd);
    if (::fchmod(fd, mode) != 0) {
        return writeError(path, std::strerror(errno));
    }
    return writer;
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path, std::filesystem::path temporary, int fd)
    : m_path(std::move(path)), m_temporary(std::move(temporary)), m_fd(fd)
{
}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& other) noexcept
    : m_path(std::move(other.m_path)), m_temporary(std::move(other.m_temporary)),
      m_fd(std::exchange(other.m_fd, -1)), m_size(other.m_size), m_flush(std::move(other.m_flush))
{
}

AtomicFileWriter::~AtomicFileWriter() { discard(); }

void AtomicFileWriter::discard()
{
    m_flush.reset();
    if (m_fd >= 0) {
        ::close(m_fd);
        ::unlink(m_temporary.c_str());
        m_fd = -1;
    }
}

Status AtomicFileWriter::failWith(const std::string& reason)
{
    discard();
    return writeError(m_path, reason);
}

Status AtomicFileWriter::writeAll(std::string_view bytes, std::optional<std::uint64_t> offset)
{
    if (m_fd < 0) {
        return writeError(m_path, "the file is already closed");
    }
    while (!bytes.empty()) {
        const ssize_t written = offset ? ::pwrite(m_fd, bytes.data(), bytes.size(), off_t(*offset))
                                       : ::write(m_fd, bytes.data(), bytes.size());
        if (written < 0 && errno == EINTR) {
            continue;
        }
        if (written <= 0) {
            return failWith(written < 0 ? std::strerror(errno) : "nothing could be written");
        }
        if (offset) {
            *offset += std::uint64_t(written);
        } else {
#if defined(__linux__)
            // Only a hint that writing may start: commit() still waits for all of it.
            ::sync_file_range(m_fd, off_t(m_size), off_t(written), SYNC_FILE_RANGE_WRITE);
#endif
            const bool flushFromNowOn =
                m_size < kBackgroundFlushBytes && m_size + std::uint64_t(written) >= kBackgroundFlushBytes;
            m_size += std::uint64_t(written);
            if (flushFromNowOn) {
                try {
                    m_flush = std::make_unique<BackgroundFlush>(m_fd);
                } catch (const std::system_error&) {
                    // No thread to be had: commit() flushes it all, as for a short file.
                }
            }
        }
        bytes.remove_prefix(std::size_t(written));
    }
    return Done{};
}

Status AtomicFileWriter::write(std::string_view bytes) { return writeAll(bytes, std::nullopt); }

Status AtomicFileWriter::writeAt(std::uint64_t offset, std::string_view bytes)
{
    if (offset > m_size || bytes.size() > m_size - offset) {
        return failWith("bytes at " + std::to_string(offset) + " were replaced past the end of the file");
    }
    return writeAll(bytes, offset);
}

Status AtomicFileWriter::commit()
{
    if (m_fd < 0) {
        return writeError(m_path, "the file is already closed");
    }
    if (m_flush) {
        const std::optional<int> failed = m_flush->stop();
        m_flush.reset();
        if (failed) {
            return failWith(std::strerror(*failed));
        }
    }
    if (::fsync(m_fd) != 0) {
        return failWith(std::strerror(errno));
    }
    const int fd = std::exchange(m_fd, -1);
    if (::close(fd) != 0 || ::rename(m_temporary.c_str(), m_path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(m_temporary.c_str());
        return writeError(m_path, reason);
    }
    // The rename itself reaches the disk with the folder's entry.
    const std::filesystem::path folder = m_path.has_parent_path() ? m_path.parent_path() : ".";
    if (const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return Done{};
}

Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes)
{
    Expected<AtomicFileWriter> writer = AtomicFileWriter::create(path);
    if (!writer) {
        return Error{writer.error()};
    }
    if (Status written = writer->write(bytes); !written) {
        return written;
    }
    return writer->commit();
}

} // namespace platefit
