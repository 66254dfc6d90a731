// Writing a fuzz input to its per-process file (see fuzz_input.h).
#include "fuzz_input.h"

#include <fstream>
#include <system_error>

#include <unistd.h>

namespace platefit::fuzz {

std::filesystem::path inputFile(const std::uint8_t* data, std::size_t size, std::string_view extension,
                                std::string_view prefix)
{
    std::error_code ec;
    const std::filesystem::path shm = "/dev/shm";
    const std::filesystem::path base =
        std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
    // One folder per process: a detached data file a header names lands beside it.
    const std::filesystem::path folder = base / ("platefit-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder, ec);
    const std::filesystem::path path = folder / ("input" + std::string(extension));
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(prefix.data(), std::streamsize(prefix.size()));
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

} // namespace platefit::fuzz
