// Reading and writing bone surfaces and plates: binary and ASCII STL, OBJ.
// Every failure names the file and what is wrong with it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/expected.h"
#include "core/file_io.h"
#include "core/progress.h"
#include "mesh/tri_mesh.h"

namespace platefit {

enum class StlFormat { Binary, Ascii };

struct LoadOptions {
    float scale = 1.0f;           // positions are multiplied by this after reading
    Progress* progress = nullptr; // told "loading": read, then cleaned
};

// What loading did to the file's triangles, for the user to see.
struct LoadReport {
    std::size_t trianglesRead = 0;
    std::size_t nonFiniteDropped = 0;  // a coordinate was NaN or Inf
    std::size_t degenerateRemoved = 0; // zero area or repeated corner
    std::size_t verticesWelded = 0;
    // What is odd about the input, naming the file. They say what is wrong, not
    // which option to pass: the CLI adds its flags (see the fields below).
    std::vector<std::string> warnings;
    // What is worth knowing but not wrong: how the input's orientation was read.
    std::vector<std::string> notes;
    // The size suggests units other than mm (a warning says so) ...
    bool implausibleSize = false;
    // ... and the scale to mm of the unit it is most likely in, when a common one fits.
    std::optional<float> likelyScale;
    // A volume's surface: how many smaller pieces were left out (a warning says so).
    std::size_t piecesDropped = 0;
};

struct LoadedMesh {
    TriMesh mesh; // welded, cleaned, with vertex normals
    LoadReport report;
};

// Reads .stl (binary or ASCII, decided by content, not by the header's first word)
// or .obj, drops non-finite and degenerate triangles, welds, scales, computes
// normals. Fails when nothing usable is left.
Expected<LoadedMesh> loadMesh(const std::filesystem::path& path, const LoadOptions& options = {});

// The checks every bone surface gets, read from a file or made from a volume:
// degenerate triangles are removed (counted in the report), and a size that
// suggests units other than mm (the diagonal once multiplied by scale) adds a
// warning and the likely unit's scale. Fails when no triangle is left.
// The extent, when known, saves a pass over the mesh.
Status checkBoneSurface(const std::filesystem::path& path, float scale, LoadedMesh& loaded,
                        std::optional<MeshExtent> extent = std::nullopt);

// The raw readers, as the file has it (no welding).
// nonFiniteDropped counts triangles skipped for NaN/Inf coordinates.
Expected<TriMesh> readStl(const std::filesystem::path& path, std::size_t* nonFiniteDropped = nullptr);
// An STL welded as it is read (as weldIdenticalPositions would, without the
// soup), with its normals and extent. progress hears "loading" from 0 to
// kStlReadShare as a binary file's triangles are read (the joining and the
// clean-up after are the caller's).
inline constexpr double kStlReadShare = 0.6;
Expected<WeldedMesh> readStlWelded(const std::filesystem::path& path, std::size_t* nonFiniteDropped = nullptr,
                                   Progress* progress = nullptr);
Expected<TriMesh> readObj(const std::filesystem::path& path, std::size_t* nonFiniteDropped = nullptr);

// An OBJ's polylines (`l` elements), by the object or group that holds them:
// the ring element meshes name their ports this way.
struct ObjPolyline {
    std::string name;
    std::vector<std::uint32_t> vertices; // every line's vertices in turn, checked in range
    std::size_t lines = 0;               // how many `l` elements they came from
};

struct ObjContent {
    TriMesh mesh; // the faces, triangulated, as the file has them (no welding)
    std::vector<ObjPolyline> polylines;
    std::size_t nonFiniteDropped = 0; // triangles skipped for NaN/Inf coordinates
};

// OBJ text as readObj reads a file; every message starts with `prefix`
// ("cannot read 'x.obj': ").
Expected<ObjContent> parseObj(std::string_view text, const std::string& prefix);

// An STL written one mesh after another, as one STL of all their triangles
// (nothing is copied into a combined mesh first), in blocks of
// limits::kWriteBlockBytes through an AtomicFileWriter: the file appears whole
// at commit() or, when the writer is dropped first, not at all.
class StlFileWriter {
public:
    static Expected<StlFileWriter> create(const std::filesystem::path& path, StlFormat format);

    // Throws std::invalid_argument when a triangle refers to a missing vertex;
    // fails when the file cannot be written, or when a binary STL would hold
    // more triangles than its count can say.
    Status add(const TriMesh& mesh);
    // The binary header's triangle count is written now that it is known.
    Status commit();

    std::size_t triangles() const { return m_triangles; }

private:
    StlFileWriter(const std::filesystem::path& path, AtomicFileWriter file, StlFormat format);
    Status flushIfFull();
    Status flush();

    std::filesystem::path m_path;
    AtomicFileWriter m_file;
    StlFormat m_format;
    std::string m_block; // bytes not yet handed to m_file
    std::size_t m_triangles = 0;
};

Status writeStl(const std::filesystem::path& path, const TriMesh& mesh, StlFormat format = StlFormat::Binary);
// The meshes one after another in one file (StlFileWriter).
Status writeStl(const std::filesystem::path& path, std::span<const TriMesh* const> meshes,
                StlFormat format = StlFormat::Binary);

} // namespace platefit
