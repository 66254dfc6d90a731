// The Embree scenes a Surface is built of (see detail/surface_scenes.h).
#include "planning/bone/detail/surface_scenes.h"

#include <algorithm>
#include <cmath>

#include "core/page_prefault.h"

namespace platefit::detail {

namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "Embree reads positions as packed float3");
static_assert(sizeof(glm::uvec3) == 3 * sizeof(unsigned), "Embree reads triangles as packed uint3");

// Build quality by size. CPU time of the build (robust scene) and of a pick,
// on the skull and its subdivisions, this 2-core machine:
//   100k triangles: HIGH 32 ms, LOW 30 ms; picks 0.36 vs 0.46 us
//   400k triangles: HIGH 130 ms, LOW 45 ms
//   1.6M triangles: HIGH 510 ms, LOW 190 ms; picks 1.0 vs 1.25 us
// (MEDIUM builds no faster than HIGH.) Small meshes get HIGH's faster queries
// for free; on large ones LOW saves a third of a second of loading, and a
// baseline (about a hundred queries) stays far below a millisecond.
constexpr std::size_t kHighQualityMaxTriangles = 250'000;

} // namespace

RTCBuildQuality buildQualityFor(std::size_t triangles)
{
    return triangles <= kHighQualityMaxTriangles ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_LOW;
}

const char* errorName(RTCError code)
{
    switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    default: return "unknown error";
    }
}

Error buildError(const std::string& what) { return fail("cannot build the surface: " + what); }

void ErrorSink::onError(void* user, RTCError code, const char* message)
{
    auto& sink = *static_cast<ErrorSink*>(user);
    const std::lock_guard lock(sink.mutex);
    if (sink.message.empty()) {
        sink.message = std::string("Embree ") + errorName(code) + ": " + (message ? message : "");
    }
}

std::string ErrorSink::first()
{
    const std::lock_guard lock(mutex);
    return message;
}

Expected<RTCDevice> newDevice(ErrorSink& errors)
{
    RTCDevice device = rtcNewDevice(nullptr);
    if (!device) {
        return buildError(std::string("no Embree device: ") + errorName(rtcGetDeviceError(nullptr)));
    }
    rtcSetDeviceErrorFunction(device, &ErrorSink::onError, &errors);
    return device;
}

Expected<std::shared_ptr<const TriMesh>> checkedMesh(std::shared_ptr<const TriMesh> mesh)
{
    if (!mesh || mesh->empty()) {
        return buildError("the mesh has no triangles");
    }
    const std::size_t vertexCount = mesh->positions.size();
    for (const auto& t : mesh->triangles) {
        if (t.x >= vertexCount || t.y >= vertexCount || t.z >= vertexCount) {
            return buildError("a triangle refers to vertex " + std::to_string(std::max({t.x, t.y, t.z})) +
                              " of " + std::to_string(vertexCount));
        }
    }
    for (const auto& p : mesh->positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            return buildError("a vertex has a NaN or infinite coordinate");
        }
    }
    if (mesh->normals.size() != vertexCount) {
        auto withNormals = std::make_shared<TriMesh>(*mesh);
        computeVertexNormals(*withNormals);
        mesh = std::move(withNormals);
    }
    return mesh;
}

std::vector<glm::vec3> paddedPositions(const std::vector<glm::vec3>& positions)
{
    std::vector<glm::vec3> padded;
    reservePrefaulted(padded, positions.size() + 1);
    padded.assign(positions.begin(), positions.end());
    padded.push_back(glm::vec3(0.0f));
    return padded;
}

RTCScene triangleScene(RTCDevice device, const std::vector<glm::vec3>& padded,
                       std::span<const glm::uvec3> triangles)
{
    RTCScene scene = rtcNewScene(device);
    if (!scene) {
        return nullptr;
    }
    // Robust traversal: cascade rays along grid lines must not slip between triangles.
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    const RTCBuildQuality quality = buildQualityFor(triangles.size());
    rtcSetSceneBuildQuality(scene, quality);
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (geometry) {
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, padded.data(), 0,
                                   sizeof(glm::vec3), padded.size() - 1);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles.data(), 0,
                                   sizeof(glm::uvec3), triangles.size());
        rtcSetGeometryBuildQuality(geometry, quality);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(scene);
    return scene;
}

SurfacePieces::~SurfacePieces()
{
    for (RTCScene scene : scenes) {
        if (scene) {
            rtcReleaseScene(scene);
        }
    }
    if (device) {
        rtcReleaseDevice(device);
    }
}

} // namespace platefit::detail

namespace platefit {

Surface::Impl::~Impl()
{
    if (scene) {
        rtcReleaseScene(scene);
    }
    if (device) {
        rtcReleaseDevice(device);
    }
}

} // namespace platefit
