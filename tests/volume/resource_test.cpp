// Every reader, given an input that claims a huge number of elements (10^12
// voxels, 2^32 - 1 triangles, a vertex index of 10^12, counts of 10^12 in
// JSON), fails with a message in well under a second of CPU and with less
// than 100 MB of memory resident; and the STL writer streams, holding a block
// and never the whole file. Each read runs in a child process, so that
// its peak resident memory (getrusage) is its own; a read that hangs is
// killed after a generous 30 s of wall time and fails the test.
#include <doctest/doctest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/limits.h"
#include "mesh/mesh_io.h"
#include "planning/catalog/detail/catalog_io.h"
#include "planning/plan/plan.h"
#include "support/test_files.h"
#include "support/volume_writers.h"

using namespace platefit;

namespace {

struct ChildResult {
    bool finished = false; // not killed for taking too long
    bool refused = false;  // the read failed with a message, as it must
    double cpuSeconds = 0.0;
    long residentGrowthKb = 0; // peak resident memory beyond what the child started with
};

long peakResidentKb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// Runs call() in a child process and measures it; see ChildResult.
ChildResult inChild(const std::function<bool()>& call)
{
    int pipeFds[2];
    REQUIRE(::pipe(pipeFds) == 0);
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        ::close(pipeFds[0]);
        const long before = peakResidentKb();
        const bool refused = call();
        const long growth = peakResidentKb() - before;
        [[maybe_unused]] const auto written = ::write(pipeFds[1], &growth, sizeof growth);
        ::_exit(refused ? 0 : 1);
    }
    ::close(pipeFds[1]);
    ChildResult result;
    int status = 0;
    rusage usage{};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::wait4(pid, &status, 0, &usage);
            ::close(pipeFds[0]);
            return result;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    result.finished = true;
    result.refused = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    result.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    if (::read(pipeFds[0], &result.residentGrowthKb, sizeof result.residentGrowthKb) !=
        sizeof result.residentGrowthKb) {
        result.residentGrowthKb = -1;
    }
    ::close(pipeFds[0]);
    return result;
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

// Sets a 16-bit element (0028,xxxx) of a little-endian DICOM file, with the VR
// written (explicit) or not (implicit).
std::string withDicomUs(std::string bytes, char element, std::uint16_t value)
{
    const std::string tag{'\x28', '\x00', element, '\x00'};
    for (const std::string& form : {std::string("US\x02\x00", 4), std::string("\x02\x00\x00\x00", 4)}) {
        const std::size_t at = bytes.find(tag + form);
        if (at != std::string::npos) {
            bytes[at + 8] = char(value & 0xff);
            bytes[at + 9] = char(value >> 8);
            return bytes;
        }
    }
    FAIL("no (0028,00" << int(element) << ") element in the test's DICOM file");
    return bytes;
}

} // namespace

TEST_CASE("every reader refuses a claim of 10^12 elements in under a second and 100 MB")
{
    const auto dir = test::scratchDir("volume/resource_claims");
    std::vector<std::pair<std::string, std::function<bool()>>> readers;
    const auto volume = [&](const std::filesystem::path& path) {
        return [path] { return !readVolume(path).ok(); };
    };

    // Binary STL: its count field holds at most 2^32 - 1; the file holds one triangle.
    std::string stl(84 + 50, '\0');
    stl[80] = stl[81] = stl[82] = stl[83] = '\xff';
    test::writeBytes(dir / "claim.stl", stl);
    readers.push_back({"binary STL", [&] { return !readStl(dir / "claim.stl").ok(); }});
    // ASCII STL has no count: a 4 GB (sparse) text is refused unread.
    test::writeBytes(dir / "ascii.stl", "solid huge\n");
    std::filesystem::resize_file(dir / "ascii.stl", limits::kMaxFileBytes + 1);
    readers.push_back({"ASCII STL", [&] { return !readStl(dir / "ascii.stl").ok(); }});
    test::writeBytes(dir / "claim.obj", "v 0 0 0\nv 1 0 0\nf 1 2 1000000000000\n");
    readers.push_back({"OBJ", [&] { return !readObj(dir / "claim.obj").ok(); }});
    test::writeBytes(dir / "claim.json",
                     R"({"version": 1000000000000, "mesh": {"path": "a.stl"}, "plates": []})");
    readers.push_back({"plan", [&] { return !loadPlan(dir / "claim.json").ok(); }});
    readers.push_back(
        {"catalog",
         [] { return !parsePlates(R"({"format_version": 1000000000000, "plates": []})", "claim").ok(); }});

    const std::string claim = "10000 10000 10000";
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {});
    test::writeBytes(dir / "claim.nrrd",
                     replaced(test::readAll(dir / "a.nrrd"), "sizes: 8 7 6", "sizes: " + claim));
    readers.push_back({"NRRD", volume(dir / "claim.nrrd")});
    test::writeNrrd(dir / "g.nrrd", test::smallBallVolume(), {}, true);
    test::writeBytes(dir / "claimgz.nrrd",
                     replaced(test::readAll(dir / "g.nrrd"), "sizes: 8 7 6", "sizes: " + claim));
    readers.push_back({"NRRD gzip", volume(dir / "claimgz.nrrd")});
    test::writeNifti(dir / "a.nii", test::smallBallVolume(), {});
    std::string nii = test::readAll(dir / "a.nii");
    for (int d = 1; d <= 3; ++d) {
        nii[std::size_t(40 + 2 * d)] = char(10000 & 0xff);
        nii[std::size_t(41 + 2 * d)] = char(10000 >> 8);
    }
    test::writeBytes(dir / "claim.nii", nii);
    readers.push_back({"NIfTI", volume(dir / "claim.nii")});
    test::writeGzip(dir / "claim.nii.gz", nii);
    readers.push_back({"NIfTI gzip", volume(dir / "claim.nii.gz")});
    for (const bool compressed : {false, true}) {
        const std::string name = compressed ? "z" : "r";
        test::writeMetaImage(dir / (name + ".mha"), test::smallBallVolume(), {}, compressed);
        test::writeBytes(dir / (name + "claim.mha"), replaced(test::readAll(dir / (name + ".mha")),
                                                              "DimSize = 8 7 6", "DimSize = " + claim));
        readers.push_back({compressed ? "MetaImage zlib" : "MetaImage", volume(dir / (name + "claim.mha"))});
    }
    // 1024 x 1024 x 800 floats (3.4 GB) passes the voxel limit: a compressed
    // file claiming it must not allocate it before the data is there (defect 8).
    test::writeMetaImage(dir / "f.mha", test::smallBallVolume(), {VoxelType::Float32, 1.0f, 0.0f}, true);
    test::writeBytes(dir / "big.mha",
                     replaced(test::readAll(dir / "f.mha"), "DimSize = 8 7 6", "DimSize = 1024 1024 800"));
    readers.push_back({"MetaImage zlib, 3.4 GB", volume(dir / "big.mha")});
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    const std::string inr = replaced(
        replaced(replaced(test::readAll(dir / "a.inr"), "XDIM=8", "XDIM=10000"), "YDIM=7", "YDIM=10000"),
        "ZDIM=6", "ZDIM=10000");
    test::writeBytes(dir / "claim.inr", inr);
    readers.push_back({"INR", volume(dir / "claim.inr")});
    test::writeGzip(dir / "claim.inr.gz", inr);
    readers.push_back({"INR gzip", volume(dir / "claim.inr.gz")});
    // DICOM: 65535 x 65535 pixels per slice (its largest) in slices that hold 8 x 7.
    const auto series = dir / "series";
    test::writeDicomSeries(series, test::smallBallVolume(), "1.2.3");
    for (const auto& entry : std::filesystem::directory_iterator(series)) {
        test::writeBytes(entry.path(),
                         withDicomUs(withDicomUs(test::readAll(entry.path()), '\x10', 65535), '\x11', 65535));
    }
    readers.push_back({"DICOM", volume(series)});

    for (const auto& [name, read] : readers) {
        INFO(name);
        const ChildResult result = inChild(read);
        REQUIRE(result.finished);
        CHECK(result.refused);
        CHECK(result.cpuSeconds < 1.0);
        CHECK(result.residentGrowthKb >= 0);
        CHECK(result.residentGrowthKb < 100 * 1024);
        MESSAGE(name << ": " << result.cpuSeconds * 1000.0 << " ms CPU, +" << result.residentGrowthKb / 1024
                     << " MB resident");
    }
}

TEST_CASE("writing a 100 MB STL holds one block of it in memory, not the file")
{
    const auto dir = test::scratchDir("volume/resource_write");
    // 2 million triangles: 100 MB of binary STL, 250 MB of ASCII.
    TriMesh mesh;
    const std::size_t count = 2'000'000;
    for (std::size_t t = 0; t < count; ++t) {
        const float x = float(t % 2000);
        const float y = float(t / 2000);
        const auto base = std::uint32_t(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), {{x, y, 0.0f}, {x + 1.0f, y, 0.0f}, {x, y + 1.0f, 0.5f}});
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    for (const StlFormat format : {StlFormat::Binary, StlFormat::Ascii}) {
        const auto path = dir / (format == StlFormat::Binary ? "binary.stl" : "ascii.stl");
        const ChildResult result = inChild([&] { return writeStl(path, mesh, format).ok(); });
        REQUIRE(result.finished);
        CHECK(result.refused); // here: the write succeeded
        CHECK(result.residentGrowthKb < 16 * 1024);
        MESSAGE(path.filename().string()
                << ": +" << result.residentGrowthKb / 1024 << " MB resident while writing "
                << std::filesystem::file_size(path) / 1000000 << " MB");
        const auto read = readStl(path);
        REQUIRE(read.ok());
        CHECK(read->triangles.size() == count);
    }
}
