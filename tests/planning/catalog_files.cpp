#include "planning/catalog_files.h"

#include <doctest/doctest.h>

#include "planning/catalog/catalog.h"
#include "support/test_files.h"

namespace platefit::test {

std::filesystem::path writeCatalogFile(const std::string& name, const std::string& text)
{
    const std::filesystem::path path = scratchDir("catalog_" + name) / name;
    writeBytes(path, text);
    return path;
}

std::string checkRefused(const std::string& name, const std::string& text, const std::string& problem)
{
    CAPTURE(name);
    const Expected<Catalog> catalog = Catalog::fromFile(writeCatalogFile(name, text));
    REQUIRE_FALSE(catalog.ok());
    CHECK_MESSAGE(catalog.error().find(name) != std::string::npos, catalog.error());
    CHECK_MESSAGE(catalog.error().find(problem) != std::string::npos, catalog.error());
    return catalog.error();
}

} // namespace platefit::test
