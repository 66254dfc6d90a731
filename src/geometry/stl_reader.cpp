// Reading STL files, binary or ASCII. The format is decided by content: many
// binary files start their 80-byte header with "solid", so the word alone
// proves nothing; a size of exactly 84 + 50 * count bytes does.
#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "geometry/file_io.h"
#include "geometry/mesh_io.h"
#include "geometry/page_prefault.h"
#include "geometry/parallel_shares.h"
#include "geometry/welder.h"

namespace platefit {

static_assert(std::endian::native == std::endian::little,
              "binary STL is little-endian and is read by memcpy");

namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPreambleBytes = kHeaderBytes + 4;
constexpr std::size_t kTriangleBytes = 50;

// Collects the file's triangles, skipping those with a NaN or infinite
// coordinate: as a soup (three fresh positions each), or welded as they arrive.
class TriangleCollector {
public:
    TriangleCollector(std::size_t expectedTriangles, StlCorners corners)
    {
        if (corners == StlCorners::Welded) {
            // A closed surface has about half as many vertices as triangles.
            m_welder.emplace(expectedTriangles, expectedTriangles / 2 + 16);
        } else {
            reservePrefaulted(m_soup.positions, 3 * expectedTriangles);
            reservePrefaulted(m_soup.triangles, expectedTriangles);
        }
    }

    void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
    {
        for (const glm::vec3& p : {a, b, c}) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                ++m_nonFinite;
                return;
            }
        }
        if (m_welder) {
            m_welder->add(a, b, c);
            return;
        }
        const auto base = static_cast<std::uint32_t>(m_soup.positions.size());
        m_soup.positions.insert(m_soup.positions.end(), {a, b, c});
        m_soup.triangles.push_back({base, base + 1, base + 2});
    }

    // The triangles `later` collected, after these; both welded.
    void append(TriangleCollector&& later)
    {
        m_nonFinite += later.m_nonFinite;
        m_welder->append(std::move(*later.m_welder));
    }

    TriMesh finish(std::size_t* nonFiniteDropped)
    {
        if (nonFiniteDropped) {
            *nonFiniteDropped = m_nonFinite;
        }
        return m_welder ? m_welder->finish() : std::move(m_soup);
    }

private:
    std::optional<Welder> m_welder;
    TriMesh m_soup;
    std::size_t m_nonFinite = 0;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// keyword is lower case.
bool equalsIgnoreCase(std::string_view word, std::string_view keyword)
{
    return word.size() == keyword.size() &&
           std::equal(word.begin(), word.end(), keyword.begin(),
                      [](char x, char y) { return std::tolower(static_cast<unsigned char>(x)) == y; });
}

bool startsWithSolid(std::string_view bytes)
{
    const auto first = std::find_if_not(bytes.begin(), bytes.end(), isSpace);
    const std::string_view rest(first, bytes.end());
    return rest.size() >= 5 && equalsIgnoreCase(rest.substr(0, 5), "solid") &&
           (rest.size() == 5 || isSpace(rest[5]));
}

// Text has no control bytes but whitespace; a binary STL's triangle count
// (byte 83 is zero below 16 million triangles) and floats always do.
bool looksLikeText(std::string_view bytes)
{
    const std::string_view head = bytes.substr(0, 1024);
    return std::none_of(head.begin(), head.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u < 0x20 && !isSpace(c);
    });
}

// The ASCII grammar: solid name, { facet normal n n n, outer loop,
// 3 x vertex x y z, endloop, endfacet }, endsolid name; possibly several solids.
class AsciiStlParser {
public:
    AsciiStlParser(std::string_view text, const std::filesystem::path& path, StlCorners corners)
        : m_text(text), m_path(path), m_triangles(text.size() / 250, corners)
    {
    }

    Expected<TriMesh> parse(std::size_t* nonFiniteDropped)
    {
        while (true) {
            const std::string_view word = next();
            if (word.empty()) {
                break;
            }
            if (!equalsIgnoreCase(word, "solid")) {
                return unexpected(word, "'solid'");
            }
            skipName();
            if (auto status = parseSolid(); !status) {
                return fail(status.error());
            }
        }
        return m_triangles.finish(nonFiniteDropped);
    }

private:
    Status parseSolid()
    {
        while (true) {
            const std::string_view word = next();
            if (word.empty()) {
                return fail(where() + "file ends before 'endsolid'");
            }
            if (equalsIgnoreCase(word, "endsolid")) {
                skipName();
                return Done{};
            }
            if (!equalsIgnoreCase(word, "facet")) {
                return unexpected(word, "'facet' or 'endsolid'");
            }
            if (auto status = parseFacet(); !status) {
                return status;
            }
        }
    }

    Status parseFacet()
    {
        glm::vec3 normal; // recomputed from the corners; read only to check the syntax
        Status status = expect("normal");
        if (status) {
            status = readVector(normal);
        }
        if (status) {
            status = expect("outer");
        }
        if (status) {
            status = expect("loop");
        }
        glm::vec3 corners[3];
        for (int k = 0; k < 3 && status; ++k) {
            const std::string_view word = next();
            if (!equalsIgnoreCase(word, "vertex")) {
                return unexpected(word, "'vertex' (a facet has 3 vertices, this one has " +
                                            std::to_string(k) + ")");
            }
            status = readVector(corners[k]);
        }
        if (status) {
            status = expect("endloop");
        }
        if (status) {
            status = expect("endfacet");
        }
        if (status) {
            m_triangles.add(corners[0], corners[1], corners[2]);
        }
        return status;
    }

    Status readVector(glm::vec3& v)
    {
        for (int k = 0; k < 3; ++k) {
            std::string_view word = next();
            if (word.empty()) {
                return unexpected(word, "a number");
            }
            std::string_view digits = word.front() == '+' ? word.substr(1) : word;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v[k]);
            // Out-of-range values are not NaN: they become Inf and are dropped as such.
            if (ec == std::errc::result_out_of_range) {
                const float infinity = std::numeric_limits<float>::infinity();
                v[k] = digits.front() == '-' ? -infinity : infinity;
            } else if (ec != std::errc() || end != digits.data() + digits.size()) {
                return fail(where() + "'" + std::string(word) + "' is not a number");
            }
        }
        return Done{};
    }

    Status expect(std::string_view keyword)
    {
        const std::string_view word = next();
        if (!equalsIgnoreCase(word, keyword)) {
            return unexpected(word, "'" + std::string(keyword) + "'");
        }
        return Done{};
    }

    Error unexpected(std::string_view word, const std::string& wanted) const
    {
        if (word.empty()) {
            return fail(where() + "file ends where " + wanted + " should follow");
        }
        std::string shown(word.substr(0, 40));
        if (word.size() > 40) {
            shown += "...";
        }
        return fail(where() + "expected " + wanted + ", found '" + shown + "'");
    }

    std::string where() const
    {
        return "cannot read " + quotedPath(m_path) + ": line " + std::to_string(m_tokenLine) + ": ";
    }

    std::string_view next()
    {
        while (m_pos < m_text.size() && isSpace(m_text[m_pos])) {
            m_line += m_text[m_pos] == '\n';
            ++m_pos;
        }
        const std::size_t start = m_pos;
        while (m_pos < m_text.size() && !isSpace(m_text[m_pos])) {
            ++m_pos;
        }
        m_tokenLine = m_line;
        return m_text.substr(start, m_pos - start);
    }

    // A solid's name is the rest of its line; a file written on one line has
    // its first keyword there, so the name stops at it.
    void skipName()
    {
        while (true) {
            const std::size_t pos = m_pos;
            const std::size_t line = m_line;
            const std::string_view word = next();
            const bool keyword = equalsIgnoreCase(word, "facet") || equalsIgnoreCase(word, "endsolid") ||
                                 equalsIgnoreCase(word, "solid");
            if (word.empty() || m_line != line || keyword) {
                m_pos = pos;
                m_line = line;
                return;
            }
        }
    }

    std::string_view m_text;
    const std::filesystem::path& m_path;
    TriangleCollector m_triangles;
    std::size_t m_pos = 0;
    std::size_t m_line = 1;
    std::size_t m_tokenLine = 1;
};

glm::vec3 readVec3(const char* bytes)
{
    glm::vec3 v;
    std::memcpy(&v, bytes, sizeof v);
    return v;
}

void addBinaryTriangles(TriangleCollector& triangles, const char* triangle, std::size_t count)
{
    for (std::size_t t = 0; t < count; ++t, triangle += kTriangleBytes) {
        // Skip the stored facet normal: it is often wrong or zero, and recomputed anyway.
        triangles.add(readVec3(triangle + 12), readVec3(triangle + 24), readVec3(triangle + 36));
    }
}

// The triangles of a binary STL, read block by block from just after the
// preamble so the file is never held whole (80 MB at 1.6 M triangles, all of
// it fresh memory to fault in). Bytes after the last triangle are padding
// some exporters add, and are not read. Welded, a large file is read in a
// share of its triangles per hardware thread, each share welded on its own
// and then joined to those before it (Welder::append): the same mesh as one
// weld of the whole, in about half the time on two cores.
Expected<TriMesh> readBinaryTriangles(const InputFile& file, const std::filesystem::path& path,
                                      std::uint32_t count, std::size_t* nonFiniteDropped, StlCorners corners)
{
    constexpr std::size_t kMinTrianglesPerShare = 50000;
    const std::size_t shares = corners == StlCorners::Welded ? sharesFor(count, kMinTrianglesPerShare) : 1;
    const auto start = [&](std::size_t share) { return std::uint64_t{shareStart(count, share, shares)}; };
    std::vector<TriangleCollector> collected;
    collected.reserve(shares);
    for (std::size_t share = 0; share < shares; ++share) {
        // The first share ends up holding them all.
        collected.emplace_back(share == 0 ? count : start(share + 1) - start(share), corners);
    }
    std::vector<char> failed(shares, 0);
    runShares(shares, [&](std::size_t share) {
        constexpr std::uint64_t kBlockTriangles = 8192;
        std::vector<char> block(kBlockTriangles * kTriangleBytes);
        for (std::uint64_t t = start(share); t < start(share + 1);) {
            const std::uint64_t triangles = std::min(start(share + 1) - t, kBlockTriangles);
            if (!file.readAt(block.data(), triangles * kTriangleBytes, kPreambleBytes + t * kTriangleBytes)) {
                failed[share] = 1;
                return;
            }
            addBinaryTriangles(collected[share], block.data(), triangles);
            t += triangles;
        }
    });
    if (std::find(failed.begin(), failed.end(), 1) != failed.end()) {
        return fail(cannotRead(path) + "the file shrank or failed while it was read");
    }
    for (std::size_t share = 1; share < shares; ++share) {
        collected.front().append(std::move(collected[share]));
    }
    return collected.front().finish(nonFiniteDropped);
}

} // namespace

// The format is decided from the first bytes and the size alone: a binary
// STL's preamble says how long it is, so a file of any size (a sparse 2 GB one
// whose count is 0) is judged without reading it all. Only ASCII is read whole.
Expected<TriMesh> readStl(const std::filesystem::path& path, std::size_t* nonFiniteDropped,
                          StlCorners corners)
{
    Expected<InputFile> file = InputFile::open(path);
    if (!file) {
        return Error{file.error()};
    }
    const std::string prefix = cannotRead(path);
    const std::uint64_t size = file->size();
    if (size == 0) {
        return fail(prefix + "the file is empty");
    }
    // As much as looksLikeText looks at.
    std::string head(std::size_t(std::min<std::uint64_t>(size, 1024)), '\0');
    if (!file->read(head.data(), head.size())) {
        return fail(prefix + "the file shrank or failed while it was read");
    }
    std::uint32_t count = 0;
    std::uint64_t expectedSize = 0;
    if (size >= kPreambleBytes) {
        std::memcpy(&count, head.data() + kHeaderBytes, sizeof count);
        expectedSize = kPreambleBytes + std::uint64_t{kTriangleBytes} * count;
        if (size == expectedSize) {
            return readBinaryTriangles(*file, path, count, nonFiniteDropped, corners);
        }
    }
    if (looksLikeText(head)) {
        auto text = readWholeFile(path);
        if (!text) {
            return Error{text.error()};
        }
        if (startsWithSolid(*text)) {
            return AsciiStlParser(*text, path, corners).parse(nonFiniteDropped);
        }
        return fail(prefix + "not an STL file: text that does not start with 'solid'");
    }
    if (size < kPreambleBytes) {
        return fail(prefix + "the file is too short for a binary STL (" + std::to_string(size) +
                    " bytes; the header alone has 84)");
    }
    if (size < expectedSize) {
        const std::uint64_t complete = (size - kPreambleBytes) / kTriangleBytes;
        return fail(prefix + "file ends after " + std::to_string(complete) + " of " + std::to_string(count) +
                    " triangles (binary STL of " + std::to_string(size) + " bytes, " +
                    std::to_string(expectedSize) + " expected)");
    }
    return readBinaryTriangles(*file, path, count, nonFiniteDropped, corners);
}

} // namespace platefit
