// Writing STL files (binary by default, ASCII on request) for printing plates.
// The bytes are streamed in fixed blocks into a temporary file that replaces
// the target once it is whole (see AtomicFileWriter): a crash never leaves half
// a file, and the file is never built whole in memory.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/file_io.h"
#include "geometry/mesh_io.h"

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

void appendBytes(std::string& out, const void* data, std::size_t size)
{
    out.append(static_cast<const char*>(data), size);
}

// Collects a file's bytes in blocks of limits::kWriteBlockBytes and hands each
// full block to the writer, so a file of any size costs one block of memory.
class BlockWriter {
public:
    explicit BlockWriter(AtomicFileWriter& file) : m_file(file)
    {
        m_block.reserve(2 * limits::kWriteBlockBytes);
    }

    std::string& block() { return m_block; }

    // After each record: passes the block on once it is full.
    Status flushIfFull() { return m_block.size() >= limits::kWriteBlockBytes ? flush() : Status(Done{}); }

    Status flush()
    {
        Status written = m_file.write(m_block);
        m_block.clear();
        return written;
    }

private:
    AtomicFileWriter& m_file;
    std::string m_block;
};

Status writeBinaryStl(BlockWriter& writer, const TriMesh& mesh)
{
    static_assert(std::endian::native == std::endian::little, "binary STL is little-endian");
    std::string& out = writer.block();
    out.assign(80, ' ');
    out.replace(0, kBinaryHeader.size(), kBinaryHeader);
    const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
    appendBytes(out, &count, 4);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 normal = facetNormal(mesh, t);
        appendBytes(out, &normal, 12);
        for (int k = 0; k < 3; ++k) {
            appendBytes(out, &mesh.positions[mesh.triangles[t][k]], 12);
        }
        out.append(2, '\0'); // attribute byte count, unused
        if (Status flushed = writer.flushIfFull(); !flushed) {
            return flushed;
        }
    }
    return writer.flush();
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

Status writeAsciiStl(BlockWriter& writer, const TriMesh& mesh)
{
    std::string& out = writer.block();
    out = "solid platefit\n";
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        appendVector(out, "  facet normal", facetNormal(mesh, t));
        out += "    outer loop\n";
        for (int k = 0; k < 3; ++k) {
            appendVector(out, "      vertex", mesh.positions[mesh.triangles[t][k]]);
        }
        out += "    endloop\n  endfacet\n";
        if (Status flushed = writer.flushIfFull(); !flushed) {
            return flushed;
        }
    }
    out += "endsolid platefit\n";
    return writer.flush();
}

} // namespace

Status writeStl(const std::filesystem::path& path, const TriMesh& mesh, StlFormat format)
{
    for (const glm::uvec3& tri : mesh.triangles) {
        if (std::max({tri.x, tri.y, tri.z}) >= mesh.positions.size()) {
            throw std::invalid_argument("writeStl: a triangle refers to a missing vertex");
        }
    }
    if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
        return fail("cannot write " + quotedPath(path) + ": " + std::to_string(mesh.triangles.size()) +
                    " triangles are too many for STL");
    }
    Expected<AtomicFileWriter> file = AtomicFileWriter::create(path);
    if (!file) {
        return Error{file.error()};
    }
    BlockWriter writer(*file);
    Status written = format == StlFormat::Binary ? writeBinaryStl(writer, mesh) : writeAsciiStl(writer, mesh);
    if (!written) {
        return written; // the temporary file goes with the writer
    }
    return file->commit();
}

} // namespace platefit
