// Files for tests: scratch folders, raw writes, the shared data folder.
#include "support/test_files.h"

#include <fstream>
#include <stdexcept>

namespace platefit::test {

std::filesystem::path outputDir()
{
#ifdef PLATEFIT_TEST_OUTPUT_DIR
    const std::filesystem::path root = PLATEFIT_TEST_OUTPUT_DIR;
#else
    const std::filesystem::path root = std::filesystem::temp_directory_path() / "platefit-tests";
#endif
    std::filesystem::create_directories(root);
    return root;
}

std::filesystem::path scratchDir(const std::string& name)
{
    const std::filesystem::path dir = outputDir() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeBytes(const std::filesystem::path& path, std::string_view bytes)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) {
        throw std::runtime_error("test could not write " + path.string());
    }
}

std::filesystem::path sharedDataDir() { return PLATEFIT_SHARED_DATA_DIR; }

} // namespace platefit::test
