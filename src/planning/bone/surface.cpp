// Surface: the Embree 3 BVH over the bone mesh. Embree's errors are collected by
// the device's error callback and become the Expected error of build(); queries
// after the build only read the committed scene, so they may run concurrently.
#include "planning/bone/surface.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <mutex>
#include <string>
#include <vector>

#include "core/page_prefault.h"

namespace platefit {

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

// The closest point of triangle (a, b, c) to p, as the point and its
// barycentric (u, v): point = a + u (b - a) + v (c - a), Embree's convention.
// Classifies p against the triangle's vertex, edge and face regions.
struct TrianglePoint {
    glm::vec3 point;
    float u;
    float v;
};

TrianglePoint closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                const glm::vec3& c)
{
    const glm::vec3 ab = b - a, ac = c - a;
    // Work with p's foot on the triangle's plane: it has the same closest point,
    // and keeps the products below small for far points (no cancellation).
    const glm::vec3 normal = glm::cross(ab, ac);
    const float area2 = glm::dot(normal, normal);
    const glm::vec3 ap = area2 > 0.0f ? (p - a) - (glm::dot(p - a, normal) / area2) * normal : p - a;
    const glm::vec3 foot = a + ap;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) {
        return {a, 0.0f, 0.0f};
    }
    const glm::vec3 bp = foot - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) {
        return {b, 1.0f, 0.0f};
    }
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
        const float t = d1 / (d1 - d3);
        return {a + t * ab, t, 0.0f};
    }
    const glm::vec3 cp = foot - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) {
        return {c, 0.0f, 1.0f};
    }
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
        const float t = d2 / (d2 - d6);
        return {a + t * ac, 0.0f, t};
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f) {
        const float t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + t * (c - b), 1.0f - t, t};
    }
    const float scale = 1.0f / (va + vb + vc);
    const float u = vb * scale, v = vc * scale;
    return {a + u * ab + v * ac, u, v};
}

struct ClosestQuery {
    const TriMesh* mesh;
    glm::vec3 point;
    bool found = false;
    std::uint32_t triangle = 0;
    TrianglePoint best{};
    float distance = 0.0f;
};

bool onPointQuery(RTCPointQueryFunctionArguments* args)
{
    auto& query = *static_cast<ClosestQuery*>(args->userPtr);
    const glm::uvec3& t = query.mesh->triangles[args->primID];
    const auto& pos = query.mesh->positions;
    const TrianglePoint candidate = closestOnTriangle(query.point, pos[t.x], pos[t.y], pos[t.z]);
    const float distance = glm::length(candidate.point - query.point);
    if (distance > args->query->radius || (query.found && distance >= query.distance)) {
        return false;
    }
    query.found = true;
    query.triangle = args->primID;
    query.best = candidate;
    query.distance = distance;
    args->query->radius = distance;
    return true;
}

// Collects the triangles within the query's radius; the radius stays, so every one is visited.
struct NearQuery {
    const TriMesh* mesh;
    glm::vec3 point;
    std::vector<std::uint32_t>* triangles;
};

bool onNearQuery(RTCPointQueryFunctionArguments* args)
{
    auto& query = *static_cast<NearQuery*>(args->userPtr);
    const glm::uvec3& t = query.mesh->triangles[args->primID];
    const auto& pos = query.mesh->positions;
    const TrianglePoint candidate = closestOnTriangle(query.point, pos[t.x], pos[t.y], pos[t.z]);
    if (glm::length(candidate.point - query.point) <= args->query->radius) {
        query.triangles->push_back(args->primID);
    }
    return false;
}

// One Embree point query: `visit` sees each triangle the sphere of radius around p reaches
// (the radius it leaves in the query shrinks the sphere for the rest).
void queryAround(RTCScene scene, const glm::vec3& p, float radius, RTCPointQueryFunction visit, void* user)
{
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    RTCPointQuery query{};
    query.x = p.x;
    query.y = p.y;
    query.z = p.z;
    query.radius = radius;
    query.time = 0.0f;
    rtcPointQuery(scene, &query, &context, visit, user);
}

Error buildError(const std::string& what) { return fail("cannot build the surface: " + what); }

} // namespace

struct Surface::Impl {
    // Embree reports through a callback; the first message is what build() returns.
    struct ErrorSink {
        std::mutex mutex;
        std::string message;
    };

    static void onError(void* user, RTCError code, const char* message)
    {
        auto& sink = *static_cast<ErrorSink*>(user);
        const std::lock_guard lock(sink.mutex);
        if (sink.message.empty()) {
            sink.message = std::string("Embree ") + errorName(code) + ": " + (message ? message : "");
        }
    }

    std::string firstError()
    {
        const std::lock_guard lock(errors.mutex);
        return errors.message;
    }

    ~Impl()
    {
        if (scene) {
            rtcReleaseScene(scene);
        }
        if (device) {
            rtcReleaseDevice(device);
        }
    }

    ErrorSink errors;
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    // A copy of the positions with one spare vertex: Embree loads 16 bytes at
    // the last vertex, past the end of a packed float3 array.
    std::vector<glm::vec3> paddedPositions;
};

Expected<std::shared_ptr<const Surface>> Surface::build(std::shared_ptr<const TriMesh> mesh)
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

    auto impl = std::make_unique<Impl>();
    impl->device = rtcNewDevice(nullptr);
    if (!impl->device) {
        return buildError(std::string("no Embree device: ") + errorName(rtcGetDeviceError(nullptr)));
    }
    rtcSetDeviceErrorFunction(impl->device, &Impl::onError, &impl->errors);

    reservePrefaulted(impl->paddedPositions, vertexCount + 1);
    impl->paddedPositions.assign(mesh->positions.begin(), mesh->positions.end());
    impl->paddedPositions.push_back(glm::vec3(0.0f));

    impl->scene = rtcNewScene(impl->device);
    if (impl->scene) {
        // Robust traversal: cascade rays along grid lines must not slip between triangles.
        rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST);
        const RTCBuildQuality quality = buildQualityFor(mesh->triangles.size());
        rtcSetSceneBuildQuality(impl->scene, quality);
        RTCGeometry geometry = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        if (geometry) {
            rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                       impl->paddedPositions.data(), 0, sizeof(glm::vec3), vertexCount);
            rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                       mesh->triangles.data(), 0, sizeof(glm::uvec3), mesh->triangles.size());
            rtcSetGeometryBuildQuality(geometry, quality);
            rtcCommitGeometry(geometry);
            rtcAttachGeometry(impl->scene, geometry);
            rtcReleaseGeometry(geometry);
        }
        rtcCommitScene(impl->scene);
    }
    if (const std::string error = impl->firstError(); !error.empty()) {
        return buildError(error);
    }
    auto surface = std::shared_ptr<Surface>(new Surface(std::move(mesh), std::move(impl)));
    surface->m_bounds = boundingBox(*surface->m_mesh);
    return std::shared_ptr<const Surface>(std::move(surface));
}

Surface::Surface(std::shared_ptr<const TriMesh> mesh, std::unique_ptr<Impl> impl)
    : m_mesh(std::move(mesh)), m_impl(std::move(impl))
{
}

Surface::~Surface() = default;

std::optional<SurfaceHit> Surface::pick(const Ray& ray) const
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray.org_x = ray.origin.x;
    query.ray.org_y = ray.origin.y;
    query.ray.org_z = ray.origin.z;
    query.ray.dir_x = ray.direction.x;
    query.ray.dir_y = ray.direction.y;
    query.ray.dir_z = ray.direction.z;
    query.ray.tnear = ray.tNear;
    query.ray.tfar = ray.tFar;
    query.ray.mask = ~0u;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_impl->scene, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        return std::nullopt;
    }
    return hitOn(query.hit.primID, query.hit.u, query.hit.v, query.ray.tfar);
}

void Surface::pickMany(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits) const
{
    constexpr std::size_t kPacket = 16;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t first = 0; first < rays.size(); first += kPacket) {
        const std::size_t count = std::min(kPacket, rays.size() - first);
        alignas(64) int valid[kPacket];
        alignas(64) RTCRayHit16 packet{};
        for (std::size_t i = 0; i < kPacket; ++i) {
            valid[i] = i < count ? -1 : 0;
            if (i >= count) {
                continue;
            }
            const Ray& ray = rays[first + i];
            packet.ray.org_x[i] = ray.origin.x;
            packet.ray.org_y[i] = ray.origin.y;
            packet.ray.org_z[i] = ray.origin.z;
            packet.ray.dir_x[i] = ray.direction.x;
            packet.ray.dir_y[i] = ray.direction.y;
            packet.ray.dir_z[i] = ray.direction.z;
            packet.ray.tnear[i] = ray.tNear;
            packet.ray.tfar[i] = ray.tFar;
            packet.ray.mask[i] = ~0u;
            packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, m_impl->scene, &context, &packet);
        for (std::size_t i = 0; i < count; ++i) {
            hits[first + i] = packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID
                                  ? std::nullopt
                                  : std::optional(hitOn(packet.hit.primID[i], packet.hit.u[i],
                                                        packet.hit.v[i], packet.ray.tfar[i]));
        }
    }
}

SurfaceHit Surface::hitOn(std::uint32_t triangle, float u, float v, float distance) const
{
    const glm::uvec3& t = m_mesh->triangles[triangle];
    const auto& pos = m_mesh->positions;
    SurfaceHit hit;
    hit.point = (1.0f - u - v) * pos[t.x] + u * pos[t.y] + v * pos[t.z];
    hit.normal = interpolatedNormal(triangle, u, v);
    hit.triangle = triangle;
    hit.distance = distance;
    return hit;
}

std::optional<SurfaceHit> Surface::closestPoint(const glm::vec3& p, float maxDistance) const
{
    ClosestQuery closest{m_mesh.get(), p};
    queryAround(m_impl->scene, p, maxDistance, &onPointQuery, &closest);
    if (!closest.found) {
        return std::nullopt;
    }
    SurfaceHit hit;
    hit.point = closest.best.point;
    hit.normal = interpolatedNormal(closest.triangle, closest.best.u, closest.best.v);
    hit.triangle = closest.triangle;
    hit.distance = closest.distance;
    return hit;
}

void Surface::trianglesNear(const glm::vec3& p, float radius, std::vector<std::uint32_t>& triangles) const
{
    if (!(radius >= 0.0f) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        return;
    }
    const std::size_t first = triangles.size();
    NearQuery near{m_mesh.get(), p, &triangles};
    queryAround(m_impl->scene, p, radius, &onNearQuery, &near);
    // A high-quality BVH splits large triangles between leaves: one may be met twice.
    std::sort(triangles.begin() + std::ptrdiff_t(first), triangles.end());
    triangles.erase(std::unique(triangles.begin() + std::ptrdiff_t(first), triangles.end()), triangles.end());
}

glm::vec3 Surface::faceNormal(std::uint32_t triangle) const
{
    const glm::vec3 n = triangleAreaNormal(*m_mesh, triangle);
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

glm::vec3 Surface::interpolatedNormal(std::uint32_t triangle, float u, float v) const
{
    const glm::uvec3& t = m_mesh->triangles[triangle];
    const auto& normals = m_mesh->normals;
    const glm::vec3 n = (1.0f - u - v) * normals[t.x] + u * normals[t.y] + v * normals[t.z];
    const float length = glm::length(n);
    return length > 1e-12f ? n / length : faceNormal(triangle);
}

} // namespace platefit
