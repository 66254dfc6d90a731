// A volume too large for the memory the process may use (issue 11, defect 5):
// the viewer and the CLI say "not enough memory to open" and exit with an
// error, never abort. The limit is an address-space limit (ulimit -v) on the
// program alone, so it is skipped under AddressSanitizer, which reserves
// terabytes of address space for itself.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>

#include "support/test_files.h"

#if defined(__SANITIZE_ADDRESS__)
#define PLATEFIT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PLATEFIT_ASAN 1
#endif
#endif

namespace platefit {
#ifndef PLATEFIT_ASAN
namespace {

// 1024^3 voxels of uint8 (a sparse 1 GB file): 4 GB of floats once read.
std::filesystem::path hugeVolume(const std::filesystem::path& folder)
{
    const auto path = folder / "huge.nrrd";
    const std::string header =
        "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1024 1024 1024\nencoding: raw\n\n";
    test::writeBytes(path, header);
    std::filesystem::resize_file(path, header.size() + (std::uintmax_t{1} << 30));
    return path;
}

std::string readText(const std::filesystem::path& path)
{
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs platefit with its address space limited to 3 GB: enough to start the
// viewer and map the file, not for the voxels as floats.
int runLimited(const std::string& prefix, const std::string& arguments, const std::filesystem::path& err)
{
    const std::string command = prefix + "bash -c \"ulimit -v 3000000 && exec '" + PLATEFIT_VIEWER + "' " +
                                arguments + "\" 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace
#endif

TEST_CASE("defect 5: a volume larger than the memory there is: 'not enough memory', an exit code, no abort")
{
#ifdef PLATEFIT_ASAN
    MESSAGE("skipped under AddressSanitizer (an address-space limit cannot be set for it)");
#else
    const auto folder = test::scratchDir("viewer_program_memory");
    const auto volume = hugeVolume(folder);
    const auto cliErr = folder / "cli.txt";
    const int cli = runLimited(
        "", "convert '" + volume.string() + "' --iso 1 -o '" + (folder / "out.stl").string() + "'", cliErr);
    INFO("convert: " << readText(cliErr));
    CHECK(cli == 3);
    CHECK(readText(cliErr).find("not enough memory") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(folder / "out.stl"));

    const auto viewerErr = folder / "viewer.txt";
    const int viewer = runLimited(std::string(PLATEFIT_XVFB_RUN) + " -a -s '-screen 0 1280x1024x24' ",
                                  "'" + volume.string() + "' --iso 1 --frames 2 --size 900x640", viewerErr);
    INFO("viewer: " << readText(viewerErr));
    CHECK(viewer > 0);
    CHECK(viewer < 128); // an exit code, not a signal
    CHECK(readText(viewerErr).find("not enough memory to open '" + volume.string() + "'") !=
          std::string::npos);
#endif
}

} // namespace platefit
