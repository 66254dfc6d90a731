// FNV-1a 64 over a file, or over the names and bytes of the files a volume is read from.
#include "planning/bone/detail/bone_hash.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <vector>

#include "core/file_io.h"
#include "volume/volume.h"

namespace platefit {

namespace {

class Fnv1a64 {
public:
    void add(std::string_view bytes)
    {
        for (const char c : bytes) {
            m_hash ^= static_cast<unsigned char>(c);
            m_hash *= 0x100000001b3ull;
        }
    }

    // Through the guarded reader: a FIFO or a device (/dev/zero) is refused, never read for ever.
    Status addFile(const std::filesystem::path& path)
    {
        Expected<InputFile> in = InputFile::open(path);
        if (!in) {
            return fail(in.error()); // "cannot read 'x': it is a device"
        }
        std::array<char, 1 << 16> buffer;
        for (std::uint64_t left = in->size(); left > 0;) {
            const auto bytes = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
            if (!in->read(buffer.data(), bytes)) {
                return fail("cannot hash " + quotedPath(path) + ": reading failed");
            }
            add(std::string_view(buffer.data(), bytes));
            left -= bytes;
        }
        return Done{};
    }

    std::string hex() const
    {
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(m_hash));
        return text;
    }

private:
    std::uint64_t m_hash = 0xcbf29ce484222325ull;
};

} // namespace

Expected<std::string> hashFile(const std::filesystem::path& path)
{
    Fnv1a64 hash;
    if (Status read = hash.addFile(path); !read) {
        return Error{read.error()};
    }
    return hash.hex();
}

Expected<std::string> hashBoneSource(const std::filesystem::path& path)
{
    if (!isVolumePath(path)) {
        return hashFile(path);
    }
    const Expected<std::vector<std::filesystem::path>> files = volumeFiles(path);
    if (!files) {
        return Error{files.error()};
    }
    if (files->size() == 1 && files->front() == path) {
        return hashFile(path);
    }
    Fnv1a64 hash;
    for (const std::filesystem::path& file : *files) {
        // Each file as its name, size and bytes: a renamed slice, or bytes moved
        // from one file to the next, is a change too. The name without its
        // folder, so that the folder can be moved.
        std::error_code ec;
        const auto size = std::filesystem::file_size(file, ec);
        if (ec) {
            return fail("cannot hash '" + file.string() + "': " + ec.message());
        }
        hash.add(file.filename().string() + '\0' + std::to_string(size) + '\0');
        if (Status read = hash.addFile(file); !read) {
            return Error{read.error()};
        }
    }
    return hash.hex();
}

} // namespace platefit
