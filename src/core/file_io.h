// Safe whole-file reads and crash-safe writes, shared by every reader and writer
// of the program (meshes, volumes, plans, reports) so they fail the same way
// with the same messages: only regular files of a bounded size are read (a FIFO
// would block, /dev/zero never ends), and a write goes to a fresh temporary
// file beside its target that is renamed over it only once it is whole.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/background_flush.h"
#include "core/expected.h"
#include "core/limits.h"

namespace platefit {

// "'dir/x.stl'": how messages name a file.
std::string quotedPath(const std::filesystem::path& path);

// "cannot read 'dir/x.stl': ", the start of every reader's error message.
std::string cannotRead(const std::filesystem::path& path);

// A regular file open for reading. Opening checks the path before and after
// open (stat, open with O_NONBLOCK, fstat), so a FIFO, a device or a socket is
// refused without blocking, and a file over maxBytes is refused unread.
class InputFile {
public:
    static Expected<InputFile> open(const std::filesystem::path& path,
                                    std::uint64_t maxBytes = limits::kMaxFileBytes);

    InputFile(InputFile&& other) noexcept;
    InputFile& operator=(InputFile&& other) noexcept;
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    ~InputFile();

    int fd() const { return m_fd; }
    std::uint64_t size() const { return m_size; }
    // Reads exactly `bytes` bytes from the current position; false when the
    // file ends first or reading fails.
    bool read(char* out, std::size_t bytes);
    // Reads exactly `bytes` bytes from `offset` on, leaving the current
    // position alone (so several threads may read one file at once).
    bool readAt(char* out, std::size_t bytes, std::uint64_t offset) const;

private:
    InputFile(int fd, std::uint64_t size) : m_fd(fd), m_size(size) {}

    int m_fd = -1;
    std::uint64_t m_size = 0;
};

// The file's bytes. Fails with "cannot read 'x': <reason>" when the file is
// missing, is not a regular file, is larger than maxBytes or cannot be read;
// an empty file is not an error here.
Expected<std::string> readWholeFile(const std::filesystem::path& path,
                                    std::uint64_t maxBytes = limits::kMaxFileBytes);

// A file being written: bytes go to a temporary file made with mkstemp in the
// target's folder (a unique name, O_EXCL, so nothing planted there is followed
// and two writers never share it), and commit() flushes it to disk and renames
// it over the target. Until then the old file is untouched; a writer destroyed
// without commit() removes its temporary file. The disk starts writing each
// block as it is written, and a long file is flushed as it grows (see
// BackgroundFlush), so commit() has little left to wait for.
class AtomicFileWriter {
public:
    // Refuses a target that exists and is not a regular file (a device, a FIFO,
    // a folder): it would be replaced by a regular file.
    static Expected<AtomicFileWriter> create(const std::filesystem::path& path);

    AtomicFileWriter(AtomicFileWriter&& other) noexcept;
    AtomicFileWriter& operator=(AtomicFileWriter&&) = delete;
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
    ~AtomicFileWriter();

    // Appends bytes at the end.
    Status write(std::string_view bytes);
    // Replaces bytes already written, from offset on (a header whose counts are
    // known only at the end); the end stays where it is.
    Status writeAt(std::uint64_t offset, std::string_view bytes);
    Status commit();

private:
    AtomicFileWriter(std::filesystem::path path, std::filesystem::path temporary, int fd);
    void discard();
    Status failWith(const std::string& reason); // the temporary file goes
    // All of bytes at offset, or at the end when there is none.
    Status writeAll(std::string_view bytes, std::optional<std::uint64_t> offset);

    std::filesystem::path m_path;
    std::filesystem::path m_temporary;
    int m_fd = -1;
    std::uint64_t m_size = 0;                 // bytes written so far
    std::unique_ptr<BackgroundFlush> m_flush; // once the file is long enough to need it
};

// Writes bytes through an AtomicFileWriter: the file appears whole or not at
// all. Fails with "cannot write 'x': <reason>".
Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

} // namespace platefit
