// A surface built in pieces (a BVH per fragment under one scene of instances)
// and placed anew answers every query as the surface built whole over the
// posed mesh does, and shares its pieces' BVHs across moves.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "planning/bone/surface.h"
#include "planning/fragments/fragment_poses.h"
#include "support/fragment_shapes.h"
#include "support/synthetic_surfaces.h"
#include "support/test_meshes.h"

using namespace platefit;

namespace {

constexpr float kPointMm = 1e-4f;
constexpr float kNormal = 1e-4f;

// The symmetric blob with two pieces cut free of it, and a sphere beside it: four pieces.
TriMesh bonePieces()
{
    const TriMesh blob = test::symmetricBlobMesh(test::blobPlacement(), 5);
    const TriMesh cut = test::cutFree(test::cutFree(blob, {30.0f, 8.0f, 10.0f}, 16.0f, 2.0f),
                                      {-20.0f, -25.0f, 0.0f}, 14.0f, 2.0f);
    TriMesh sphere = test::sphereMesh(20.0f, 4);
    for (glm::vec3& p : sphere.positions) {
        p += glm::vec3(0.0f, 0.0f, 90.0f);
    }
    return test::joinedMesh(cut, sphere);
}

std::shared_ptr<const Surface> rebuilt(const TriMesh& bone, const std::vector<Fragment>& fragments,
                                       std::span<const FragmentPose> poses)
{
    auto posed = posedMesh(bone, fragments, poses);
    REQUIRE(posed);
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(*posed)));
    REQUIRE(surface);
    return *surface;
}

FragmentPose poseOf(const std::vector<Fragment>& fragments, std::uint32_t number, const glm::dvec3& degrees,
                    const glm::dvec3& shift)
{
    const Fragment& fragment = fragments[number - 1];
    return {number, std::uint32_t(fragment.triangles.size()),
            motionFromAngles(degrees, shift, fragment.centre)};
}

// Whether the triangle has a point within 1e-4 mm of p in the reference.
bool touches(const Surface& reference, std::uint32_t triangle, const glm::vec3& p)
{
    std::vector<std::uint32_t> touching;
    reference.trianglesNear(p, kPointMm, touching);
    return std::find(touching.begin(), touching.end(), triangle) != touching.end();
}

// The same pick: both miss, or both hit the same triangle (or, at an edge,
// one the reference has there too) at the same point and distance, within
// 1e-4 mm across the surface: a ray meeting it at a glancing angle may slide
// 1e-4 / cos(incidence) along it for the rounding of its way into a piece.
bool samePick(const Surface& reference, const Ray& ray, const std::optional<SurfaceHit>& expected,
              const std::optional<SurfaceHit>& got)
{
    if (expected.has_value() != got.has_value()) {
        return false;
    }
    if (!expected) {
        return true;
    }
    const float incidence = std::max(std::abs(glm::dot(ray.direction, reference.faceNormal(expected->triangle))), 1e-3f);
    if (glm::length(expected->point - got->point) * incidence > kPointMm ||
        std::abs(expected->distance - got->distance) * incidence > kPointMm) {
        return false;
    }
    if (expected->triangle == got->triangle) {
        return glm::length(expected->normal - got->normal) <= kNormal;
    }
    return touches(reference, got->triangle, got->point);
}

// The same closest point: none for both, or the same distance within 1e-4 mm
// and the same point on the same triangle; or, in a tie (p as far from
// another triangle, as from a vertex every triangle round it shares), a point
// at that distance on a triangle the reference has there too.
bool sameClosest(const Surface& reference, const std::optional<SurfaceHit>& expected,
                 const std::optional<SurfaceHit>& got)
{
    if (expected.has_value() != got.has_value()) {
        return false;
    }
    if (!expected) {
        return true;
    }
    if (std::abs(expected->distance - got->distance) > kPointMm) {
        return false;
    }
    if (expected->triangle == got->triangle) {
        return glm::length(expected->point - got->point) <= kPointMm &&
               glm::length(expected->normal - got->normal) <= kNormal;
    }
    return touches(reference, got->triangle, got->point);
}

std::vector<std::uint32_t> sortedNear(const Surface& surface, const glm::vec3& p, float radius)
{
    std::vector<std::uint32_t> near;
    surface.trianglesNear(p, radius, near);
    std::sort(near.begin(), near.end());
    return near;
}

glm::vec3 uniformIn(const Box& box, float margin, std::mt19937& random)
{
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const glm::vec3 t(unit(random), unit(random), unit(random));
    return box.min - glm::vec3(margin) + t * (box.size() + glm::vec3(2.0f * margin));
}

glm::vec3 randomUnit(std::mt19937& random)
{
    std::normal_distribution<float> gauss;
    return glm::normalize(glm::vec3(gauss(random), gauss(random), gauss(random)));
}

std::vector<Ray> randomRays(const Box& box, std::size_t count, std::mt19937& random)
{
    std::vector<Ray> rays;
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 origin = box.centre() + 1.5f * box.diagonal() * randomUnit(random);
        rays.push_back({origin, glm::normalize(uniformIn(box, 0.0f, random) - origin)});
    }
    return rays;
}

// Every query of `pieces` against `reference` (the posed mesh built whole), at random.
void checkSameAnswers(const Surface& pieces, const Surface& reference, std::uint32_t seed)
{
    std::mt19937 random(seed);
    const Box& box = reference.bounds();
    CHECK(glm::length(pieces.bounds().min - box.min) < kPointMm);
    CHECK(glm::length(pieces.bounds().max - box.max) < kPointMm);
    REQUIRE(pieces.mesh().positions.size() == reference.mesh().positions.size());
    float farthestVertex = 0.0f;
    for (std::size_t v = 0; v < reference.mesh().positions.size(); ++v) {
        farthestVertex =
            std::max(farthestVertex, glm::length(pieces.mesh().positions[v] - reference.mesh().positions[v]));
    }
    CHECK(farthestVertex < 1e-5f);

    const std::vector<Ray> rays = randomRays(box, 2000, random);
    std::vector<std::optional<SurfaceHit>> packets(rays.size()), referencePackets(rays.size());
    pieces.pickMany(rays, packets);
    reference.pickMany(rays, referencePackets);
    int hits = 0, pickMisses = 0, packetMisses = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const auto expected = reference.pick(rays[i]);
        hits += expected ? 1 : 0;
        pickMisses += samePick(reference, rays[i], expected, pieces.pick(rays[i])) ? 0 : 1;
        packetMisses += samePick(reference, rays[i], referencePackets[i], packets[i]) ? 0 : 1;
    }
    CHECK(hits > 1000); // most rays meet the bone: the checks are of hits, not of misses
    CHECK(pickMisses == 0);
    CHECK(packetMisses == 0);

    int closestMisses = 0, boundedMisses = 0, bounded = 0;
    for (int i = 0; i < 1000; ++i) {
        const glm::vec3 p = uniformIn(box, 10.0f, random);
        closestMisses += sameClosest(reference, reference.closestPoint(p), pieces.closestPoint(p)) ? 0 : 1;
        const auto within = reference.closestPoint(p, 2.0f);
        bounded += within ? 1 : 0;
        boundedMisses += sameClosest(reference, within, pieces.closestPoint(p, 2.0f)) ? 0 : 1;
    }
    CHECK(closestMisses == 0);
    CHECK(boundedMisses == 0);
    CHECK(bounded > 20);

    // Near the surface: the same triangles, but for those within 1e-4 mm of the radius.
    std::uniform_int_distribution<std::size_t> vertex(0, reference.mesh().positions.size() - 1);
    int nearMisses = 0;
    std::size_t found = 0;
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 p = reference.mesh().positions[vertex(random)] + 2.0f * randomUnit(random);
        const std::vector<std::uint32_t> got = sortedNear(pieces, p, 3.0f);
        const std::vector<std::uint32_t> surely = sortedNear(reference, p, 3.0f - kPointMm);
        const std::vector<std::uint32_t> maybe = sortedNear(reference, p, 3.0f + kPointMm);
        found += got.size();
        const bool same = std::includes(got.begin(), got.end(), surely.begin(), surely.end()) &&
                          std::includes(maybe.begin(), maybe.end(), got.begin(), got.end());
        nearMisses += same ? 0 : 1;
    }
    CHECK(nearMisses == 0);
    CHECK(found > 500 * 10);

    std::uniform_int_distribution<std::uint32_t> triangle(0, std::uint32_t(reference.mesh().triangles.size() - 1));
    std::uniform_real_distribution<float> barycentric(0.0f, 0.5f);
    int normalMisses = 0;
    for (int i = 0; i < 1000; ++i) {
        const std::uint32_t t = triangle(random);
        const float u = barycentric(random), v = barycentric(random);
        normalMisses += glm::length(pieces.faceNormal(t) - reference.faceNormal(t)) <= kNormal &&
                                glm::length(pieces.interpolatedNormal(t, u, v) -
                                            reference.interpolatedNormal(t, u, v)) <= kNormal
                            ? 0
                            : 1;
    }
    CHECK(normalMisses == 0);
}

} // namespace

TEST_CASE("a bone in pieces, moved and moved again, answers as the posed mesh built whole")
{
    const TriMesh bone = bonePieces();
    const std::vector<Fragment> fragments = findFragments(bone);
    REQUIRE(fragments.size() == 4);
    const auto whole = Surface::build(std::make_shared<const TriMesh>(bone));
    REQUIRE(whole);
    CHECK((*whole)->pieceCount() == 0);

    // First two pieces moved, then the first back home and the others moved.
    const std::vector<FragmentPose> first{poseOf(fragments, 2, {0.0, 8.0, 3.0}, {0.0, 4.0, 0.0}),
                                          poseOf(fragments, 4, {90.0, 0.0, 30.0}, {15.0, -5.0, 2.0})};
    const std::vector<FragmentPose> second{poseOf(fragments, 2, {-20.0, 0.0, 5.0}, {1.0, 2.0, -3.0}),
                                           poseOf(fragments, 3, {0.0, 0.0, 45.0}, {0.0, 0.0, 10.0}),
                                           poseOf(fragments, 1, {2.0, 0.0, 0.0}, {0.5, 0.0, 0.0})};
    const auto built = posedSurface(**whole, fragments, first);
    REQUIRE_MESSAGE(built, built.error());
    CHECK((*built)->pieceCount() == 4);
    checkSameAnswers(**built, *rebuilt(bone, fragments, first), 1);

    const auto moved = posedSurface(**built, fragments, second);
    REQUIRE_MESSAGE(moved, moved.error());
    CHECK((*moved)->sharesPiecesWith(**built)); // the pieces' BVHs are the same ones, not built again
    checkSameAnswers(**moved, *rebuilt(bone, fragments, second), 2);

    // Every piece home again: the bone as scanned.
    const auto home = posedSurface(**moved, fragments, {});
    REQUIRE(home);
    CHECK((*home)->sharesPiecesWith(**built));
    checkSameAnswers(**home, **whole, 3);

    // A bone built in pieces again has pieces of its own.
    const auto again = posedSurface(**whole, fragments, first);
    REQUIRE(again);
    CHECK_FALSE((*again)->sharesPiecesWith(**built));
    CHECK_FALSE((*whole)->sharesPiecesWith(**whole));
}

TEST_CASE("threads query a surface in pieces while its pieces are placed anew")
{
    const TriMesh bone = bonePieces();
    const std::vector<Fragment> fragments = findFragments(bone);
    const auto whole = Surface::build(std::make_shared<const TriMesh>(bone)).value();
    const std::vector<FragmentPose> poses{poseOf(fragments, 2, {0.0, 8.0, 0.0}, {0.0, 4.0, 0.0})};
    const std::shared_ptr<const Surface> surface = posedSurface(*whole, fragments, poses).value();
    std::mt19937 random(7);
    const std::vector<Ray> rays = randomRays(surface->bounds(), 400, random);
    std::vector<std::optional<SurfaceHit>> expected;
    for (const Ray& ray : rays) {
        expected.push_back(surface->pick(ray));
    }
    std::atomic<int> differing{0};
    std::atomic<bool> placing{true};
    std::vector<std::thread> readers;
    for (int r = 0; r < 2; ++r) {
        readers.emplace_back([&] {
            do {
                for (std::size_t i = 0; i < rays.size(); ++i) {
                    const auto hit = surface->pick(rays[i]);
                    if (hit.has_value() != expected[i].has_value() ||
                        (hit && (hit->point != expected[i]->point || hit->triangle != expected[i]->triangle))) {
                        ++differing;
                    }
                }
            } while (placing);
        });
    }
    int placements = 0;
    for (int k = 0; k < 100; ++k) {
        const std::vector<FragmentPose> next{poseOf(fragments, 2, {0.0, 8.0 + k, 0.0}, {0.0, 4.0, 0.0})};
        placements += posedSurface(*surface, fragments, next) ? 1 : 0;
    }
    placing = false;
    for (std::thread& reader : readers) {
        reader.join();
    }
    CHECK(placements == 100);
    CHECK(differing == 0);
}

TEST_CASE("a mesh is built in pieces only when each triangle is in one piece and no vertex in two")
{
    const TriMesh boxes =
        test::joinedMesh(test::boxMesh({0, 0, 0}, {1, 1, 1}), test::boxMesh({5, 0, 0}, {6, 1, 1}));
    const auto mesh = std::make_shared<const TriMesh>(boxes);
    const auto triangles = [](std::uint32_t first, std::uint32_t end) {
        std::vector<std::uint32_t> range;
        for (std::uint32_t t = first; t < end; ++t) {
            range.push_back(t);
        }
        return range;
    };
    const std::vector<glm::dmat4> two(2, glm::dmat4(1.0));
    const auto error = [&](std::vector<std::vector<std::uint32_t>> pieces, std::span<const glm::dmat4> at) {
        const auto built = Surface::buildInPieces(mesh, std::move(pieces), at);
        return built ? std::string() : built.error();
    };
    CHECK(error({triangles(0, 12), triangles(12, 24)}, two).empty());
    CHECK(error({triangles(0, 6), triangles(6, 24)}, two).find("pieces may share no vertex") != std::string::npos);
    CHECK(error({triangles(0, 12), triangles(11, 24)}, two).find("triangle 11 is in piece 0 and piece 1") !=
          std::string::npos);
    CHECK(error({triangles(0, 12), triangles(12, 23)}, two).find("triangle 23 is in no piece") !=
          std::string::npos);
    CHECK(error({triangles(0, 12), triangles(12, 25)}, two).find("names triangle 24 of 24") != std::string::npos);
    CHECK(error({triangles(0, 24), {}}, two).find("piece 1 has no triangles") != std::string::npos);
    CHECK(error({triangles(0, 24)}, two).find("2 placements for 1 pieces") != std::string::npos);
    std::vector<glm::dmat4> notANumber = two;
    notANumber[1][3][0] = std::nan("");
    CHECK(error({triangles(0, 12), triangles(12, 24)}, notANumber).find("piece 1") != std::string::npos);

    const auto whole = Surface::build(mesh).value();
    CHECK(whole->placed(two).error().find("built whole") != std::string::npos);
    const auto inPieces = Surface::buildInPieces(mesh, {triangles(0, 12), triangles(12, 24)}, two).value();
    CHECK(inPieces->placed(std::vector<glm::dmat4>(3, glm::dmat4(1.0))).error().find("3 placements") !=
          std::string::npos);
}
