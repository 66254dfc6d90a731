// Broken volume files: each is refused with a message naming the file and the problem.
#include <doctest/doctest.h>

#include "support/test_files.h"
#include "support/volume_writers.h"

using namespace platefit;

namespace {

// The error for a file, which must name the file.
std::string errorOf(const std::filesystem::path& path)
{
    const Expected<Volume> v = readVolume(path);
    if (v.ok()) {
        return "(no error)";
    }
    CHECK(v.error().find(path.filename().string()) != std::string::npos);
    return v.error();
}

std::string withLine(std::string text, const std::string& line, const std::string& replacement)
{
    const std::size_t at = text.find(line);
    REQUIRE(at != std::string::npos);
    return text.replace(at, line.size(), replacement);
}

bool has(const std::string& message, const std::string& part)
{
    INFO(message);
    return message.find(part) != std::string::npos;
}

} // namespace

TEST_CASE("wrong magic")
{
    const std::filesystem::path dir = test::scratchDir("volume/bad_magic");
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.nrrd", "NRRX" + test::readAll(dir / "a.nrrd").substr(4));
    CHECK(has(errorOf(dir / "b.nrrd"), "not a NRRD file"));
    test::writeNifti(dir / "a.nii", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.nii", withLine(test::readAll(dir / "a.nii"), std::string("n+1\0", 4), "abc"));
    CHECK(has(errorOf(dir / "b.nii"), "magic"));
    test::writeBytes(dir / "c.nii", std::string(400, 'x'));
    CHECK(has(errorOf(dir / "c.nii"), "sizeof_hdr"));
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.inr", "#INRIMAGE-5#{" + test::readAll(dir / "a.inr").substr(13));
    CHECK(has(errorOf(dir / "b.inr"), "not an INRIMAGE-4 file"));
    test::writeBytes(dir / "b.mha", "hello world\n");
    CHECK(has(errorOf(dir / "b.mha"), "not a MetaImage file"));
}

TEST_CASE("header fields missing")
{
    const std::filesystem::path dir = test::scratchDir("volume/bad_fields");
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.nrrd", withLine(test::readAll(dir / "a.nrrd"), "sizes: 8 7 6\n", ""));
    CHECK(has(errorOf(dir / "b.nrrd"), "no 'sizes' field"));
    test::writeBytes(dir / "c.nrrd", withLine(test::readAll(dir / "a.nrrd"), "encoding: raw\n", ""));
    CHECK(has(errorOf(dir / "c.nrrd"), "no 'encoding' field"));
    test::writeMetaImage(dir / "a.mha", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.mha", withLine(test::readAll(dir / "a.mha"), "DimSize = 8 7 6\n", ""));
    CHECK(has(errorOf(dir / "b.mha"), "no 'DimSize' field"));
    test::writeBytes(dir / "c.mha", withLine(test::readAll(dir / "a.mha"), "ElementDataFile", "ElementFile"));
    CHECK(has(errorOf(dir / "c.mha"), "no 'ElementDataFile' field"));
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.inr", withLine(test::readAll(dir / "a.inr"), "ZDIM=6\n", "\n\n\n\n\n\n\n"));
    CHECK(has(errorOf(dir / "b.inr"), "no 'ZDIM' field"));
    test::writeBytes(dir / "c.inr", withLine(test::readAll(dir / "a.inr"), "##}", "###"));
    CHECK(has(errorOf(dir / "c.inr"), "never ends"));
}

TEST_CASE("data shorter than the header says")
{
    const std::filesystem::path dir = test::scratchDir("volume/bad_short");
    const std::size_t bytes = 8 * 7 * 6 * 2;
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {});
    std::string nrrd = test::readAll(dir / "a.nrrd");
    test::writeBytes(dir / "b.nrrd", nrrd.substr(0, nrrd.size() - 10));
    CHECK(has(errorOf(dir / "b.nrrd"),
              "data ends after " + std::to_string(bytes - 10) + " of " + std::to_string(bytes) + " bytes"));
    test::writeNifti(dir / "a.nii", test::smallBallVolume(), {});
    const std::string nii = test::readAll(dir / "a.nii");
    test::writeBytes(dir / "b.nii", nii.substr(0, nii.size() - 1));
    CHECK(has(errorOf(dir / "b.nii"), "data ends after"));
    test::writeBytes(dir / "c.nii", nii.substr(0, 200));
    CHECK(has(errorOf(dir / "c.nii"), "ends inside the 348-byte NIfTI header"));
    test::writeMetaImage(dir / "a.mhd", test::smallBallVolume(), {});
    test::writeBytes(dir / "a.raw", test::readAll(dir / "a.raw").substr(0, 100));
    CHECK(has(errorOf(dir / "a.mhd"), "data ends after 100 of"));
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.inr", test::readAll(dir / "a.inr").substr(0, 256));
    CHECK(has(errorOf(dir / "b.inr"), "data ends after 0 of"));
    test::writeNrrd(dir / "c.nhdr", test::smallBallVolume(), {}, false, true);
    std::filesystem::remove(dir / "c.raw");
    CHECK(has(errorOf(dir / "c.nhdr"), "c.raw"));
}

TEST_CASE("unsupported voxel types")
{
    const std::filesystem::path dir = test::scratchDir("volume/bad_type");
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.nrrd", withLine(test::readAll(dir / "a.nrrd"), "type: short", "type: int64"));
    CHECK(has(errorOf(dir / "b.nrrd"), "unsupported voxel type 'int64'"));
    test::writeBytes(dir / "c.nrrd",
                     withLine(test::readAll(dir / "a.nrrd"), "encoding: raw", "encoding: bzip2"));
    CHECK(has(errorOf(dir / "c.nrrd"), "unsupported encoding 'bzip2'"));
    test::writeNifti(dir / "a.nii", test::smallBallVolume(), {});
    std::string nii = test::readAll(dir / "a.nii");
    nii[70] = char(128); // RGB24
    nii[71] = 0;
    test::writeBytes(dir / "b.nii", nii);
    CHECK(has(errorOf(dir / "b.nii"), "unsupported NIfTI datatype 128"));
    test::writeMetaImage(dir / "a.mha", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.mha", withLine(test::readAll(dir / "a.mha"), "MET_SHORT", "MET_LONG_LONG"));
    CHECK(has(errorOf(dir / "b.mha"), "unsupported voxel type 'MET_LONG_LONG'"));
    test::writeInr(dir / "a.inr", test::smallBallVolume(), {});
    test::writeBytes(dir / "b.inr",
                     withLine(test::readAll(dir / "a.inr"), "TYPE=signed fixed", "TYPE=packed      "));
    CHECK(has(errorOf(dir / "b.inr"), "unsupported voxel type 'packed'"));
}

TEST_CASE("gzip errors")
{
    const std::filesystem::path dir = test::scratchDir("volume/bad_gzip");
    test::writeNifti(dir / "a.nii.gz", test::smallBallVolume(), {}, true);
    const std::string gz = test::readAll(dir / "a.nii.gz");
    test::writeBytes(dir / "b.nii.gz", gz.substr(0, gz.size() / 2));
    CHECK(has(errorOf(dir / "b.nii.gz"), "gzip data ends early"));
    std::string corrupt = gz;
    for (std::size_t i = 20; i < 60; ++i) {
        corrupt[i] = char(corrupt[i] ^ 0x5a);
    }
    test::writeBytes(dir / "c.nii.gz", corrupt);
    CHECK(has(errorOf(dir / "c.nii.gz"), "gzip data is corrupt"));
    test::writeNrrd(dir / "a.nrrd", test::smallBallVolume(), {}, true);
    const std::string nrrd = test::readAll(dir / "a.nrrd");
    test::writeBytes(dir / "b.nrrd", nrrd.substr(0, nrrd.size() - 30));
    CHECK(has(errorOf(dir / "b.nrrd"), "gzip data ends early"));
    test::writeInr(dir / "a.inr.gz", test::smallBallVolume(), {}, true);
    const std::string inr = test::readAll(dir / "a.inr.gz");
    test::writeBytes(dir / "b.inr.gz", inr.substr(0, 40));
    CHECK(has(errorOf(dir / "b.inr.gz"), "gzip data ends early"));
}

TEST_CASE("missing files and unknown extensions")
{
    const std::filesystem::path dir = test::scratchDir("volume/bad_missing");
    CHECK(has(errorOf(dir / "none.nrrd"), "no such file"));
    CHECK(has(errorOf(dir / "none.xyz"), "not a volume"));
    test::writeBytes(dir / "empty.nii", "");
    CHECK(has(errorOf(dir / "empty.nii"), "empty"));
}
