// What a Surface holds of Embree, for the two ways of building one: a mesh
// whole (surface.cpp, one scene of its triangles) and a mesh in pieces
// (surface_pieces.cpp, each piece a scene of its own, instanced into a top
// scene with a rigid motion per piece). The queries (surface.cpp) read either.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "core/expected.h"
#include "planning/bone/surface.h"

namespace platefit::detail {

RTCBuildQuality buildQualityFor(std::size_t triangles);
const char* errorName(RTCError code);

Error buildError(const std::string& what); // "cannot build the surface: ..."

// Embree reports a device's errors through a callback; the first message is
// what the build returns.
struct ErrorSink {
    std::mutex mutex;
    std::string message;

    static void onError(void* user, RTCError code, const char* message);
    std::string first();
};

// A new device reporting into errors, or why there is none.
Expected<RTCDevice> newDevice(ErrorSink& errors);

// The mesh as Embree may read it: it has triangles, every vertex they name
// exists, every position is finite; vertex normals computed when it has none.
Expected<std::shared_ptr<const TriMesh>> checkedMesh(std::shared_ptr<const TriMesh> mesh);

// The positions with one spare vertex: Embree loads 16 bytes at the last
// vertex, past the end of a packed float3 array.
std::vector<glm::vec3> paddedPositions(const std::vector<glm::vec3>& positions);

// A committed robust scene of one triangle geometry over these triangles
// (vertex indices into padded, which stays alive as long as the scene); its
// build quality by their count. Null when Embree failed (the device says why).
RTCScene triangleScene(RTCDevice device, const std::vector<glm::vec3>& padded,
                       std::span<const glm::uvec3> triangles);

// A mesh in pieces, each piece's scene built once over the mesh's positions
// where the mesh has them: shared by every placement of the pieces, never
// changed after it is built, so threads may query it while another thread
// places the pieces anew.
struct SurfacePieces {
    SurfacePieces() = default;
    SurfacePieces(const SurfacePieces&) = delete;
    SurfacePieces& operator=(const SurfacePieces&) = delete;
    ~SurfacePieces();

    std::shared_ptr<const TriMesh> mesh;                  // every piece unmoved, with normals
    std::vector<glm::vec3> padded;                        // its positions, for Embree
    std::vector<std::vector<std::uint32_t>> triangles;    // each piece's, into mesh
    std::vector<std::vector<glm::uvec3>> corners;         // each piece's triangles, as its scene reads them
    std::vector<std::vector<std::uint32_t>> vertices;     // each piece's, ascending
    ErrorSink errors;
    RTCDevice device = nullptr;
    std::vector<RTCScene> scenes; // each piece's
};

} // namespace platefit::detail

namespace platefit {

struct Surface::Impl {
    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl();

    // The mesh's triangle an Embree hit names: the primitive itself in a mesh
    // built whole (no instance), else the primitive of that instance's piece.
    std::uint32_t triangleOf(unsigned instance, unsigned primitive) const
    {
        return instance == RTC_INVALID_GEOMETRY_ID ? primitive : pieces->triangles[instance][primitive];
    }

    RTCScene scene = nullptr; // the mesh's triangles, or the pieces' instances
    // Built whole: the device of its own, its errors, Embree's positions.
    detail::ErrorSink errors;
    RTCDevice device = nullptr;
    std::vector<glm::vec3> padded;
    // Built in pieces: the pieces (their device too), where each is placed,
    // and the box of each so placed.
    std::shared_ptr<const detail::SurfacePieces> pieces;
    std::vector<glm::dmat4> placements;
    std::vector<Box> boxes;
};

} // namespace platefit
