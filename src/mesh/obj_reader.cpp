// Reading Wavefront OBJ surfaces through tinyobjloader. Faces are parsed
// untriangulated so every index can be checked before it is used (the
// library's own triangulation reads out-of-range indices unchecked), then
// polygons are split by ear clipping, which also handles concave ones. The
// library stores a face's corner count in a byte, so the counts are taken
// from a scan of the text of our own (see scanFaceLines).
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_obj_loader.h>

#include "core/file_io.h"
#include "core/limits.h"
#include "mesh/mesh_io.h"
#include "mesh/polygon_triangulation.h"

namespace platefit {

namespace {

std::string joinLines(const std::string& text)
{
    std::string joined;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        end = end == std::string::npos ? text.size() : end;
        const std::string line = text.substr(start, end - start);
        if (line.find_first_not_of(" \t\r.") != std::string::npos) {
            joined += (joined.empty() ? "" : "; ") + line;
        }
        start = end + 1;
    }
    return joined;
}

// The corner count of every face line, in file order, counted as
// tinyobjloader reads the file (lines end at \n, \r\n or \r; a face is "f"
// and a blank, then corners separated by blanks, up to the line's end or a
// NUL): the library keeps each count in a byte, so a face of 256 corners would
// read as 0 and one of 300 as 44. Faces of fewer than 3 corners are left out,
// as the library leaves them out.
struct FaceLines {
    std::vector<std::size_t> corners;
    std::vector<std::size_t> lines; // the line number of each
};

Expected<FaceLines> scanFaceLines(std::string_view text, const std::string& prefix)
{
    FaceLines faces;
    std::size_t lineNumber = 0;
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    const auto ends = [](char c) { return c == '\r' || c == '\n' || c == '\0'; };
    for (std::size_t at = 0; at < text.size();) {
        ++lineNumber;
        std::size_t end = at;
        while (end < text.size() && text[end] != '\n' && text[end] != '\r') {
            ++end;
        }
        std::string_view line = text.substr(at, end - at);
        at = end + (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n'
                        ? 2
                        : 1);
        while (!line.empty() && blank(line.front())) {
            line.remove_prefix(1);
        }
        if (line.size() < 2 || line[0] != 'f' || !blank(line[1])) {
            continue;
        }
        std::size_t corners = 0;
        std::size_t k = 2;
        while (k < line.size() && blank(line[k])) {
            ++k;
        }
        while (k < line.size() && !ends(line[k])) {
            ++corners;
            while (k < line.size() && !ends(line[k]) && !blank(line[k])) {
                ++k;
            }
            while (k < line.size() && blank(line[k])) {
                ++k;
            }
        }
        if (corners > limits::kMaxFaceVertices) {
            return fail(prefix + "line " + std::to_string(lineNumber) + ": a face of " +
                        std::to_string(corners) + " corners; platefit reads faces of at most " +
                        std::to_string(limits::kMaxFaceVertices));
        }
        if (corners >= 3) {
            faces.corners.push_back(corners);
            faces.lines.push_back(lineNumber);
        }
    }
    return faces;
}

} // namespace

Expected<ObjContent> parseObj(std::string_view text, const std::string& prefix)
{
    const Expected<FaceLines> scanned = scanFaceLines(text, prefix);
    if (!scanned) {
        return Error{scanned.error()};
    }
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(std::string(text), "", config)) {
        return fail(prefix + joinLines(reader.Error()));
    }
    const std::vector<tinyobj::real_t>& coordinates = reader.GetAttrib().vertices;
    ObjContent content;
    TriMesh& mesh = content.mesh;
    mesh.positions.resize(coordinates.size() / 3);
    std::vector<bool> finite(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        mesh.positions[i] = {coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]};
        finite[i] = std::isfinite(mesh.positions[i].x) && std::isfinite(mesh.positions[i].y) &&
                    std::isfinite(mesh.positions[i].z);
    }
    // An index as the file gives it (0-based after the library's conversion), checked.
    auto vertexIndex = [&](int index, const std::string& what) -> Expected<std::uint32_t> {
        if (index < 0) {
            return fail(prefix + what + " has a relative vertex index that points before the first vertex");
        }
        if (static_cast<std::size_t>(index) >= mesh.positions.size()) {
            return fail(prefix + what + " refers to vertex " + std::to_string(index + 1) +
                        ", but the file has only " + std::to_string(mesh.positions.size()) + " vertices");
        }
        return static_cast<std::uint32_t>(index);
    };
    // The library's face sizes are bytes: each face takes its size from the
    // scan, which must agree with them modulo 256 and add up to the indices
    // the library kept, or the file is refused (never read shifted).
    const auto mismatch = [&](std::size_t face) {
        const std::string line = face < scanned->lines.size()
                                     ? " (line " + std::to_string(scanned->lines[face]) + ")"
                                     : std::string();
        return fail(prefix + "the faces could not be read consistently at face " + std::to_string(face + 1) +
                    line);
    };
    std::size_t faceNumber = 0;
    std::vector<std::uint32_t> corners;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        std::size_t offset = 0;
        for (const unsigned char storedSize : shape.mesh.num_face_vertices) {
            if (faceNumber >= scanned->corners.size() || scanned->corners[faceNumber] % 256 != storedSize ||
                offset + scanned->corners[faceNumber] > shape.mesh.indices.size()) {
                return mismatch(faceNumber);
            }
            const std::size_t faceSize = scanned->corners[faceNumber];
            const std::string face = "face " + std::to_string(++faceNumber);
            corners.clear();
            bool usable = true;
            for (std::size_t k = 0; k < faceSize; ++k) {
                auto index = vertexIndex(shape.mesh.indices[offset + k].vertex_index, face);
                if (!index) {
                    return Error{index.error()};
                }
                usable = usable && finite[*index];
                corners.push_back(*index);
            }
            offset += faceSize;
            const std::size_t before = mesh.triangles.size();
            triangulatePolygon(mesh.positions, corners, mesh.triangles);
            if (!usable) {
                content.nonFiniteDropped += mesh.triangles.size() - before;
                mesh.triangles.resize(before);
            }
        }
        if (offset != shape.mesh.indices.size()) {
            return mismatch(faceNumber);
        }
        if (shape.lines.indices.empty()) {
            continue;
        }
        ObjPolyline polyline{shape.name, {}, shape.lines.num_line_vertices.size()};
        for (const tinyobj::index_t& corner : shape.lines.indices) {
            auto index = vertexIndex(corner.vertex_index, "line '" + shape.name + "'");
            if (!index) {
                return Error{index.error()};
            }
            polyline.vertices.push_back(*index);
        }
        content.polylines.push_back(std::move(polyline));
    }
    if (faceNumber != scanned->corners.size()) {
        return mismatch(faceNumber);
    }
    return content;
}

Expected<TriMesh> readObj(const std::filesystem::path& path, std::size_t* nonFiniteDropped)
{
    auto read = readWholeFile(path);
    if (!read) {
        return fail(read.error());
    }
    const std::string prefix = cannotRead(path);
    if (read->empty()) {
        return fail(prefix + "the file is empty");
    }
    auto content = parseObj(*read, prefix);
    if (!content) {
        return Error{content.error()};
    }
    if (nonFiniteDropped) {
        *nonFiniteDropped = content->nonFiniteDropped;
    }
    return std::move(content->mesh);
}

} // namespace platefit
