#include "planning/catalog_files.h"

#include "support/test_files.h"

namespace platefit::test {

std::filesystem::path writeCatalogFile(const std::string& name, const std::string& text)
{
    const std::filesystem::path path = scratchDir("catalog_" + name) / name;
    writeBytes(path, text);
    return path;
}

} // namespace platefit::test
