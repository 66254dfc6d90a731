// Surface: the Embree 3 BVH over the bone mesh, built whole here (a mesh in
// pieces: surface_pieces.cpp), and the queries of either. Embree's errors are
// collected by the device's error callback and become the Expected error of
// build(); queries after the build only read the committed scene, so they may
// run concurrently.
#include "planning/bone/surface.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "planning/bone/detail/surface_scenes.h"

namespace platefit {

namespace {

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

// The mesh's triangle a point query has reached (through its piece's instance, if any).
std::uint32_t reachedTriangle(const Surface::Impl& impl, const RTCPointQueryFunctionArguments& args)
{
    const RTCPointQueryContext& context = *args.context;
    return impl.triangleOf(context.instStackSize > 0 ? context.instID[0] : RTC_INVALID_GEOMETRY_ID,
                           args.primID);
}

// Queries through instances still see the query point and radius in world
// space (Embree moves its own copy into each piece), so distances are
// measured on the mesh as placed.
struct ClosestQuery {
    const Surface::Impl* impl;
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
    const std::uint32_t triangle = reachedTriangle(*query.impl, *args);
    const glm::uvec3& t = query.mesh->triangles[triangle];
    const auto& pos = query.mesh->positions;
    const TrianglePoint candidate = closestOnTriangle(query.point, pos[t.x], pos[t.y], pos[t.z]);
    const float distance = glm::length(candidate.point - query.point);
    if (distance > args->query->radius || (query.found && distance >= query.distance)) {
        return false;
    }
    query.found = true;
    query.triangle = triangle;
    query.best = candidate;
    query.distance = distance;
    args->query->radius = distance;
    return true;
}

// Collects the triangles within the query's radius; the radius stays, so every one is visited.
struct NearQuery {
    const Surface::Impl* impl;
    const TriMesh* mesh;
    glm::vec3 point;
    std::vector<std::uint32_t>* triangles;
};

bool onNearQuery(RTCPointQueryFunctionArguments* args)
{
    auto& query = *static_cast<NearQuery*>(args->userPtr);
    const std::uint32_t triangle = reachedTriangle(*query.impl, *args);
    const glm::uvec3& t = query.mesh->triangles[triangle];
    const auto& pos = query.mesh->positions;
    const TrianglePoint candidate = closestOnTriangle(query.point, pos[t.x], pos[t.y], pos[t.z]);
    if (glm::length(candidate.point - query.point) <= args->query->radius) {
        query.triangles->push_back(triangle);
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

} // namespace

Expected<std::shared_ptr<const Surface>> Surface::build(std::shared_ptr<const TriMesh> mesh)
{
    auto checked = detail::checkedMesh(std::move(mesh));
    if (!checked) {
        return Error{checked.error()};
    }
    auto impl = std::make_unique<Impl>();
    auto device = detail::newDevice(impl->errors);
    if (!device) {
        return Error{device.error()};
    }
    impl->device = *device;
    impl->padded = detail::paddedPositions((*checked)->positions);
    impl->scene = detail::triangleScene(impl->device, impl->padded, (*checked)->triangles);
    if (const std::string error = impl->errors.first(); !error.empty()) {
        return detail::buildError(error);
    }
    auto surface = std::shared_ptr<Surface>(new Surface(std::move(*checked), std::move(impl)));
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
    return hitOn(m_impl->triangleOf(query.hit.instID[0], query.hit.primID), query.hit.u, query.hit.v,
                 query.ray.tfar);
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
                                  : std::optional(hitOn(m_impl->triangleOf(packet.hit.instID[0][i],
                                                                           packet.hit.primID[i]),
                                                        packet.hit.u[i], packet.hit.v[i], packet.ray.tfar[i]));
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
    ClosestQuery closest{m_impl.get(), m_mesh.get(), p};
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
    NearQuery near{m_impl.get(), m_mesh.get(), p, &triangles};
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
