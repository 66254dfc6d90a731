// Writing STL files (binary by default, ASCII on request) for printing plates.
// The bytes are streamed in fixed blocks into a temporary file that replaces
// the target once it is whole (see AtomicFileWriter): a crash never leaves half
// a file, and the file is never built whole in memory. Meshes can be added as
// they are made, so a file can be written while its later meshes are built.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "core/file_io.h"
#include "mesh/mesh_io.h"

namespace platefit {

namespace {

// Never "solid...": readers that trust the first word would take it for ASCII.
constexpr std::string_view kBinaryHeader = "binary STL written by platefit";

glm::vec3 facetNormal(const TriMesh& mesh, std::size_t t)
{
    const glm::vec3 n = triangleAreaNormal(mesh, t);
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f);
}

void appendBinaryTriangle(std::string& out, const TriMesh& mesh, std::size_t t)
{
    static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
    // The normal, the three corners, and an unused attribute byte count of 0.
    std::array<char, 50> record{};
    const glm::vec3 normal = facetNormal(mesh, t);
    std::memcpy(record.data(), &normal, 12);
    for (int k = 0; k < 3; ++k) {
        std::memcpy(record.data() + 12 * (k + 1), &mesh.positions[mesh.triangles[t][k]], 12);
    }
    out.append(record.data(), record.size());
}

// Shortest text that reads back as the same float, so ASCII round trips are exact.
void appendVector(std::string& out, const char* keyword, const glm::vec3& v)
{
    out += keyword;
    std::array<char, 32> buffer;
    for (int k = 0; k < 3; ++k) {
        const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v[k]);
        out += ' ';
        out.append(buffer.data(), result.ptr);
    }
    out += '\n';
}

void appendAsciiTriangle(std::string& out, const TriMesh& mesh, std::size_t t)
{
    appendVector(out, "  facet normal", facetNormal(mesh, t));
    out += "    outer loop\n";
    for (int k = 0; k < 3; ++k) {
        appendVector(out, "      vertex", mesh.positions[mesh.triangles[t][k]]);
    }
    out += "    endloop\n  endfacet\n";
}

constexpr std::size_t kCountOffset = 80; // the binary header's triangle count

} // namespace

Expected<StlFileWriter> StlFileWriter::create(const std::filesystem::path& path, StlFormat format)
{
    Expected<AtomicFileWriter> file = AtomicFileWriter::create(path);
    if (!file) {
        return Error{file.error()};
    }
    return StlFileWriter(path, std::move(*file), format);
}

StlFileWriter::StlFileWriter(const std::filesystem::path& path, AtomicFileWriter file, StlFormat format)
    : m_path(path), m_file(std::move(file)), m_format(format)
{
    m_block.reserve(2 * limits::kWriteBlockBytes);
    if (format == StlFormat::Binary) {
        m_block.assign(kCountOffset, ' ');
        m_block.replace(0, kBinaryHeader.size(), kBinaryHeader);
        m_block.append(4, '\0'); // the count, written by commit()
    } else {
        m_block = "solid platefit\n";
    }
}

Status StlFileWriter::add(const TriMesh& mesh)
{
    for (const glm::uvec3& tri : mesh.triangles) {
        if (std::max({tri.x, tri.y, tri.z}) >= mesh.positions.size()) {
            throw std::invalid_argument("writeStl: a triangle refers to a missing vertex");
        }
    }
    if (m_format == StlFormat::Binary &&
        mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max() - m_triangles) {
        return fail("cannot write " + quotedPath(m_path) + ": " +
                    std::to_string(m_triangles + mesh.triangles.size()) + " triangles are too many for STL");
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (m_format == StlFormat::Binary) {
            appendBinaryTriangle(m_block, mesh, t);
        } else {
            appendAsciiTriangle(m_block, mesh, t);
        }
        if (Status flushed = flushIfFull(); !flushed) {
            return flushed;
        }
    }
    m_triangles += mesh.triangles.size();
    return Done{};
}

Status StlFileWriter::flushIfFull()
{
    return m_block.size() >= limits::kWriteBlockBytes ? flush() : Status(Done{});
}

Status StlFileWriter::flush()
{
    Status written = m_file.write(m_block);
    m_block.clear();
    return written;
}

Status StlFileWriter::commit()
{
    if (m_format == StlFormat::Ascii) {
        m_block += "endsolid platefit\n";
    }
    if (Status flushed = flush(); !flushed) {
        return flushed; // the temporary file goes with the writer
    }
    if (m_format == StlFormat::Binary) {
        const auto count = std::uint32_t(m_triangles);
        char bytes[4];
        std::memcpy(bytes, &count, 4);
        if (Status counted = m_file.writeAt(kCountOffset, {bytes, 4}); !counted) {
            return counted;
        }
    }
    return m_file.commit();
}

Status writeStl(const std::filesystem::path& path, std::span<const TriMesh* const> meshes, StlFormat format)
{
    Expected<StlFileWriter> writer = StlFileWriter::create(path, format);
    if (!writer) {
        return Error{writer.error()};
    }
    for (const TriMesh* mesh : meshes) {
        if (Status added = writer->add(*mesh); !added) {
            return added;
        }
    }
    return writer->commit();
}

Status writeStl(const std::filesystem::path& path, const TriMesh& mesh, StlFormat format)
{
    const TriMesh* const one[] = {&mesh};
    return writeStl(path, one, format);
}

} // namespace platefit
