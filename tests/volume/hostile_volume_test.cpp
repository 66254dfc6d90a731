// Hostile volume files (issue 11, defects 4, 6, 7): FIFOs as a volume or its
// data file, sizes whose product overflows or passes the voxel limit, and
// gzip/zlib bombs that inflate past what the header needs.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include <sys/stat.h>

#include "core/limits.h"
#include "support/test_files.h"
#include "support/volume_writers.h"

using namespace platefit;

namespace {

std::string errorOf(const std::filesystem::path& path)
{
    const Expected<Volume> v = readVolume(path);
    REQUIRE_FALSE(v.ok());
    CHECK(v.error().find(path.filename().string()) != std::string::npos);
    return v.error();
}

bool has(const std::string& message, const std::string& part)
{
    INFO(message);
    return message.find(part) != std::string::npos;
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::string gzipped(const std::filesystem::path& scratch, const std::string& bytes)
{
    test::writeGzip(scratch, bytes);
    return test::readAll(scratch);
}

// Ten million zero bytes: they deflate to about 10 KB.
const std::string kBomb(10'000'000, '\0');

} // namespace

TEST_CASE("defect 4: a FIFO as a volume, or as the data file its header names, is refused without blocking")
{
    const auto dir = test::scratchDir("volume/hostile_fifo");
    for (const char* name : {"v.nrrd", "v.nii", "v.nii.gz", "v.mha", "v.inr"}) {
        INFO(name);
        REQUIRE(::mkfifo((dir / name).c_str(), 0600) == 0);
        CHECK(has(errorOf(dir / name), "it is a FIFO"));
    }
    test::writeNrrd(dir / "d.nhdr", test::smallBallVolume(), {}, false, true);
    std::filesystem::remove(dir / "d.raw");
    REQUIRE(::mkfifo((dir / "d.raw").c_str(), 0600) == 0);
    const std::string detached = errorOf(dir / "d.nhdr");
    CHECK(has(detached, "its data file"));
    CHECK(has(detached, "it is a FIFO"));
    test::writeMetaImage(dir / "m.mhd", test::smallBallVolume(), {});
    std::filesystem::remove(dir / "m.raw");
    REQUIRE(::mkfifo((dir / "m.raw").c_str(), 0600) == 0);
    CHECK(has(errorOf(dir / "m.mhd"), "it is a FIFO"));
    // A FIFO in a DICOM folder is not scanned (the scan would block on it).
    const auto series = dir / "series";
    test::writeDicomSeries(series, test::smallBallVolume(), "1.2.3");
    REQUIRE(::mkfifo((series / "zz_pipe").c_str(), 0600) == 0);
    CHECK(readVolume(series).ok());
}

TEST_CASE("defect 6: sizes that overflow or pass the voxel limit are refused before any data is read")
{
    const auto dir = test::scratchDir("volume/hostile_sizes");
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {});
    const std::string nrrd = test::readAll(dir / "a.nrrd");
    const struct {
        const char* sizes;
        const char* says;
    } nrrdCases[] = {
        // 2^16 along two axes: 2^32 voxels, which wrapped to 0 in 32 bits.
        {"sizes: 65536 65536 1", "'sizes' must be a whole number of voxels up to 65535, not 65536"},
        {"sizes: 4294967296 1 1", "not 4.29497e+09"},
        {"sizes: 1e300 2 2", "not 1e+300"},
        {"sizes: 2.5 2 2", "not 2.5"},
        {"sizes: 65535 65535 65535",
         "claims 65535 x 65535 x 65535 = 281462092005375 voxels, more than the 2147483648"},
        {"sizes: 2048 1024 1025", "= 2149580800 voxels"},
    };
    for (const auto& c : nrrdCases) {
        test::writeBytes(dir / "b.nrrd", replaced(nrrd, "sizes: 8 7 6", c.sizes));
        CHECK(has(errorOf(dir / "b.nrrd"), c.says));
    }
    test::writeMetaImage(dir / "a.mha", test::smallBallVolume(), {});
    const std::string mha = test::readAll(dir / "a.mha");
    test::writeBytes(dir / "b.mha", replaced(mha, "DimSize = 8 7 6", "DimSize = 65536 65536 1"));
    CHECK(has(errorOf(dir / "b.mha"), "'DimSize' must be a whole number of voxels up to 65535"));
    test::writeBytes(dir / "c.mha", replaced(mha, "DimSize = 8 7 6", "DimSize = 60000 60000 60000"));
    CHECK(has(errorOf(dir / "c.mha"), "voxels, more than the 2147483648"));
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    const std::string inr = test::readAll(dir / "a.inr");
    test::writeBytes(dir / "b.inr", replaced(inr, "XDIM=8", "XDIM=4294967296"));
    CHECK(has(errorOf(dir / "b.inr"), "'XDIM' must be a whole number of voxels up to 65535"));
    test::writeNifti(dir / "a.nii", test::smallBallVolume(), {});
    std::string nii = test::readAll(dir / "a.nii");
    for (int d = 1; d <= 3; ++d) {
        nii[std::size_t(40 + 2 * d)] = '\xff'; // dim[d] = 32767
        nii[std::size_t(41 + 2 * d)] = '\x7f';
    }
    test::writeBytes(dir / "b.nii", nii);
    CHECK(has(errorOf(dir / "b.nii"), "32767 x 32767 x 32767 = 35181150961663 voxels"));
}

TEST_CASE("defect 7: gzip and zlib data that inflates past the header's size is refused, in every format")
{
    const auto dir = test::scratchDir("volume/hostile_bombs");
    const std::string more = "inflates to more than the ";
    // NRRD, data attached: the header as written, then a bomb.
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {}, true);
    const std::string nrrd = test::readAll(dir / "a.nrrd");
    const std::string header = nrrd.substr(0, nrrd.find("\n\n") + 2);
    test::writeBytes(dir / "b.nrrd", header + gzipped(dir / "scratch.gz", kBomb));
    CHECK(has(errorOf(dir / "b.nrrd"), more + std::to_string(8 * 7 * 6 * 2) + " bytes the header gives"));
    // NRRD, a detached gzip data file.
    test::writeNrrd(dir / "d.nhdr", test::smallBallVolume(), {}, true, true);
    test::writeGzip(dir / "d.raw.gz", kBomb);
    CHECK(has(errorOf(dir / "d.nhdr"), more));
    // NIfTI and INR: the whole file is compressed; a valid file with a bomb after it.
    test::writeNifti(dir / "a.nii", test::smallBallVolume(), {});
    test::writeGzip(dir / "b.nii.gz", test::readAll(dir / "a.nii") + kBomb);
    CHECK(has(errorOf(dir / "b.nii.gz"), more));
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    test::writeGzip(dir / "b.inr.gz", test::readAll(dir / "a.inr") + kBomb);
    CHECK(has(errorOf(dir / "b.inr.gz"), more));
    // MetaImage: zlib data in its .zraw file.
    test::writeMetaImage(dir / "m.mhd", test::smallBallVolume(), {}, true);
    test::writeBytes(dir / "m.zraw", test::zlibCompress(kBomb));
    CHECK(has(errorOf(dir / "m.mhd"), more));
    // The same files without the bomb still read.
    for (const char* name : {"a.nrrd", "a.nii", "a.inr"}) {
        INFO(name);
        CHECK(readVolume(dir / name).ok());
    }
}
