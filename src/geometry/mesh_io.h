// Reading and writing bone surfaces and plates: binary and ASCII STL, OBJ.
// Every failure names the file and what is wrong with it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/expected.h"
#include "geometry/tri_mesh.h"

namespace platefit {

enum class StlFormat { Binary, Ascii };

struct LoadOptions {
    float scale = 1.0f; // positions are multiplied by this after reading
};

// What loading did to the file's triangles, for the user to see.
struct LoadReport {
    std::size_t trianglesRead = 0;
    std::size_t nonFiniteDropped = 0;  // a coordinate was NaN or Inf
    std::size_t degenerateRemoved = 0; // zero area or repeated corner
    std::size_t verticesWelded = 0;
    std::vector<std::string> warnings; // e.g. the size suggests other units: use --scale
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
// warning naming the --scale that would fix it. Fails when no triangle is left.
Status checkBoneSurface(const std::filesystem::path& path, float scale, LoadedMesh& loaded);

// The raw readers, as the file has it (no welding). nonFiniteDropped counts
// triangles skipped for NaN/Inf coordinates.
Expected<TriMesh> readStl(const std::filesystem::path& path, std::size_t* nonFiniteDropped = nullptr);
Expected<TriMesh> readObj(const std::filesystem::path& path, std::size_t* nonFiniteDropped = nullptr);

Status writeStl(const std::filesystem::path& path, const TriMesh& mesh, StlFormat format = StlFormat::Binary);

} // namespace platefit
