// AtomicFileWriter: the target appears whole at commit() or keeps its old bytes;
// bytes replaced at an offset stay inside the file; a file long enough to be
// flushed while it is written still arrives byte for byte.
#include <doctest/doctest.h>

#include <string>

#include "core/file_io.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

std::string contentsOf(const std::filesystem::path& path) { return readWholeFile(path).value(); }

// How many files dir holds (one more than expected: a temporary file left behind).
std::size_t filesIn(const std::filesystem::path& dir)
{
    std::size_t count = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++count;
    }
    return count;
}

// out.bin, holding "old", alone in a fresh folder of that name.
std::filesystem::path oldTarget(const std::string& folder)
{
    const auto path = test::scratchDir(folder) / "out.bin";
    test::writeBytes(path, "old");
    return path;
}

} // namespace

TEST_CASE("an atomic write replaces the target only at commit, and bytes can be replaced in place")
{
    const auto path = oldTarget("atomic_writer");
    auto writer = AtomicFileWriter::create(path);
    REQUIRE(writer.ok());
    REQUIRE(writer->write("0123456789").ok());
    REQUIRE(writer->write("abc").ok());
    CHECK(contentsOf(path) == "old"); // not yet
    REQUIRE(writer->writeAt(2, "XY").ok());
    REQUIRE(writer->writeAt(11, "ZZ").ok()); // up to the end exactly
    REQUIRE(writer->commit().ok());
    CHECK(contentsOf(path) == "01XY456789aZZ");
    CHECK(filesIn(path.parent_path()) == 1);
}

TEST_CASE("bytes replaced past the end fail, and the old file stays with no temporary file left")
{
    const auto path = oldTarget("atomic_writer_past_end");
    auto writer = AtomicFileWriter::create(path);
    REQUIRE(writer.ok());
    REQUIRE(writer->write("0123").ok());
    const Status past = writer->writeAt(3, "XY");
    REQUIRE_FALSE(past.ok());
    CHECK(past.error().find("cannot write '" + path.string() + "'") != std::string::npos);
    CHECK(past.error().find("past the end") != std::string::npos);
    CHECK_FALSE(writer->commit().ok());
    CHECK(contentsOf(path) == "old");
    CHECK(filesIn(path.parent_path()) == 1);
}

TEST_CASE("a writer dropped before commit leaves the old file and no temporary file")
{
    const auto path = oldTarget("atomic_writer_dropped");
    {
        auto writer = AtomicFileWriter::create(path);
        REQUIRE(writer.ok());
        // Long enough that it is being flushed in the background when dropped.
        const std::string block(1 << 20, 'x');
        for (int k = 0; k < 12; ++k) {
            REQUIRE(writer->write(block).ok());
        }
    }
    CHECK(contentsOf(path) == "old");
    CHECK(filesIn(path.parent_path()) == 1);
}

TEST_CASE("a long file, flushed while it is written, arrives byte for byte")
{
    const auto dir = test::scratchDir("atomic_writer_long");
    const auto path = dir / "long.bin";
    auto created = AtomicFileWriter::create(path);
    REQUIRE(created.ok());
    // 24 MB in blocks of 1 MB, each byte depending on its block and position;
    // the writer is moved half-way, when it is being flushed already.
    const auto blockOf = [](int k) {
        std::string block(1 << 20, '\0');
        for (std::size_t i = 0; i < block.size(); ++i) {
            block[i] = char((i * 31 + std::size_t(k) * 7) & 0xff);
        }
        return block;
    };
    std::string expected;
    for (int k = 0; k < 12; ++k) {
        expected += blockOf(k);
        REQUIRE(created->write(blockOf(k)).ok());
    }
    AtomicFileWriter writer(std::move(*created));
    for (int k = 12; k < 24; ++k) {
        expected += blockOf(k);
        REQUIRE(writer.write(blockOf(k)).ok());
    }
    REQUIRE(writer.writeAt(5, "head").ok());
    expected.replace(5, 4, "head");
    REQUIRE(writer.commit().ok());
    CHECK(contentsOf(path) == expected);
    CHECK(filesIn(dir) == 1);
}
