// Surface of a mesh in pieces: each piece's scene built once (SurfacePieces),
// instanced into a top scene with its placement. Placing the pieces anew makes
// only a top scene and the moved mesh; the pieces' scenes are shared, read
// only, by every surface placing them.
#include "planning/bone/surface.h"

#include <cmath>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "planning/bone/detail/surface_scenes.h"

namespace platefit {

namespace {

Status checkPlacements(std::span<const glm::dmat4> placements, std::size_t pieces)
{
    if (placements.size() != pieces) {
        return detail::buildError(std::to_string(placements.size()) + " placements for " +
                                  std::to_string(pieces) + " pieces");
    }
    for (std::size_t i = 0; i < placements.size(); ++i) {
        for (int column = 0; column < 4; ++column) {
            for (int row = 0; row < 4; ++row) {
                if (!std::isfinite(placements[i][column][row])) {
                    return detail::buildError("the placement of piece " + std::to_string(i) +
                                              " has a NaN or infinite entry");
                }
            }
        }
    }
    return Done{};
}

// Each piece's triangles, their corners and its vertices, checked: every
// triangle in one piece, no vertex in two.
Status splitIntoPieces(const TriMesh& mesh, std::vector<std::vector<std::uint32_t>> pieces,
                       detail::SurfacePieces& split)
{
    constexpr std::uint32_t kNone = ~0u;
    std::vector<std::uint32_t> pieceOfTriangle(mesh.triangles.size(), kNone);
    std::vector<std::uint32_t> pieceOfVertex(mesh.positions.size(), kNone);
    split.corners.resize(pieces.size());
    split.vertices.resize(pieces.size());
    for (std::uint32_t piece = 0; piece < pieces.size(); ++piece) {
        const std::string name = "piece " + std::to_string(piece);
        if (pieces[piece].empty()) {
            return detail::buildError(name + " has no triangles");
        }
        for (const std::uint32_t t : pieces[piece]) {
            if (t >= mesh.triangles.size()) {
                return detail::buildError(name + " names triangle " + std::to_string(t) + " of " +
                                          std::to_string(mesh.triangles.size()));
            }
            if (pieceOfTriangle[t] != kNone) {
                return detail::buildError("triangle " + std::to_string(t) + " is in piece " +
                                          std::to_string(pieceOfTriangle[t]) + " and " + name);
            }
            pieceOfTriangle[t] = piece;
            const glm::uvec3& corners = mesh.triangles[t];
            split.corners[piece].push_back(corners);
            for (int k = 0; k < 3; ++k) {
                std::uint32_t& owner = pieceOfVertex[corners[k]];
                if (owner != kNone && owner != piece) {
                    return detail::buildError("vertex " + std::to_string(corners[k]) + " is in piece " +
                                              std::to_string(owner) + " and " + name +
                                              ": pieces may share no vertex");
                }
                owner = piece;
            }
        }
    }
    for (std::uint32_t t = 0; t < pieceOfTriangle.size(); ++t) {
        if (pieceOfTriangle[t] == kNone) {
            return detail::buildError("triangle " + std::to_string(t) + " is in no piece");
        }
    }
    for (std::uint32_t v = 0; v < pieceOfVertex.size(); ++v) {
        if (pieceOfVertex[v] != kNone) {
            split.vertices[pieceOfVertex[v]].push_back(v);
        }
    }
    split.triangles = std::move(pieces);
    return Done{};
}

// A committed scene of one instance per piece (its geometry ID the piece's
// number) at its placement; null when Embree failed.
RTCScene instanceScene(const detail::SurfacePieces& pieces, std::span<const glm::dmat4> placements)
{
    RTCScene scene = rtcNewScene(pieces.device);
    if (!scene) {
        return nullptr;
    }
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    for (std::size_t i = 0; i < pieces.scenes.size(); ++i) {
        RTCGeometry instance = rtcNewGeometry(pieces.device, RTC_GEOMETRY_TYPE_INSTANCE);
        if (!instance) {
            continue; // the device holds the error
        }
        rtcSetGeometryInstancedScene(instance, pieces.scenes[i]);
        const glm::mat4 transform(placements[i]);
        rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, glm::value_ptr(transform));
        rtcCommitGeometry(instance);
        rtcAttachGeometryByID(scene, instance, unsigned(i));
        rtcReleaseGeometry(instance);
    }
    rtcCommitScene(scene);
    return scene;
}

} // namespace

Expected<std::shared_ptr<const Surface>> Surface::buildInPieces(std::shared_ptr<const TriMesh> mesh,
                                                                std::vector<std::vector<std::uint32_t>> pieces,
                                                                std::span<const glm::dmat4> placements)
{
    auto checked = detail::checkedMesh(std::move(mesh));
    if (!checked) {
        return Error{checked.error()};
    }
    if (Status placeable = checkPlacements(placements, pieces.size()); !placeable) {
        return Error{placeable.error()};
    }
    auto split = std::make_shared<detail::SurfacePieces>();
    if (Status splitted = splitIntoPieces(**checked, std::move(pieces), *split); !splitted) {
        return Error{splitted.error()};
    }
    auto device = detail::newDevice(split->errors);
    if (!device) {
        return Error{device.error()};
    }
    split->device = *device;
    split->mesh = std::move(*checked);
    split->padded = detail::paddedPositions(split->mesh->positions);
    for (const std::vector<glm::uvec3>& corners : split->corners) {
        split->scenes.push_back(detail::triangleScene(split->device, split->padded, corners));
    }
    if (const std::string error = split->errors.first(); !error.empty()) {
        return detail::buildError(error);
    }
    // From here on the pieces are shared read only: placing them reads the
    // device's error of its own thread, not a sink they all write to.
    rtcSetDeviceErrorFunction(split->device, nullptr, nullptr);
    auto impl = std::make_unique<Impl>();
    impl->placements.assign(placements.begin(), placements.end());
    impl->pieces = std::move(split);
    return placedPieces(std::move(impl), nullptr);
}

Expected<std::shared_ptr<const Surface>> Surface::placed(std::span<const glm::dmat4> placements) const
{
    if (!m_impl->pieces) {
        return detail::buildError("a surface built whole has no pieces to place");
    }
    if (Status placeable = checkPlacements(placements, pieceCount()); !placeable) {
        return Error{placeable.error()};
    }
    auto impl = std::make_unique<Impl>();
    impl->placements.assign(placements.begin(), placements.end());
    impl->pieces = m_impl->pieces;
    return placedPieces(std::move(impl), this);
}

Expected<std::shared_ptr<const Surface>> Surface::placedPieces(std::unique_ptr<Impl> impl, const Surface* previous)
{
    const detail::SurfacePieces& pieces = *impl->pieces;
    impl->scene = instanceScene(pieces, impl->placements);
    if (const RTCError error = rtcGetDeviceError(pieces.device); error != RTC_ERROR_NONE) {
        return detail::buildError(std::string("Embree ") + detail::errorName(error) + " placing the pieces");
    }
    // The mesh copied (a memcpy of it all), and only the pieces that moved moved in it.
    auto mesh = std::make_shared<TriMesh>(previous ? *previous->m_mesh : *pieces.mesh);
    impl->boxes.resize(pieces.vertices.size());
    Box bounds = Box::none();
    for (std::size_t i = 0; i < pieces.vertices.size(); ++i) {
        const glm::dmat4& placement = impl->placements[i];
        const bool moved = placement != (previous ? previous->m_impl->placements[i] : glm::dmat4(1.0));
        if (moved) {
            // Turned, then shifted, in double precision.
            const glm::dmat3 turn(placement);
            const glm::dvec3 shift(placement[3]);
            for (const std::uint32_t v : pieces.vertices[i]) {
                mesh->positions[v] = glm::vec3(turn * glm::dvec3(pieces.mesh->positions[v]) + shift);
                mesh->normals[v] = glm::vec3(turn * glm::dvec3(pieces.mesh->normals[v]));
            }
        }
        if (moved || !previous) {
            impl->boxes[i] = Box::none();
            for (const std::uint32_t v : pieces.vertices[i]) {
                impl->boxes[i].include(mesh->positions[v]);
            }
        } else {
            impl->boxes[i] = previous->m_impl->boxes[i];
        }
        bounds.include(impl->boxes[i]);
    }
    auto surface = std::shared_ptr<Surface>(new Surface(std::move(mesh), std::move(impl)));
    surface->m_bounds = bounds;
    return std::shared_ptr<const Surface>(std::move(surface));
}

std::size_t Surface::pieceCount() const { return m_impl->pieces ? m_impl->pieces->scenes.size() : 0; }

bool Surface::sharesPiecesWith(const Surface& other) const
{
    return m_impl->pieces && m_impl->pieces == other.m_impl->pieces;
}

} // namespace platefit
