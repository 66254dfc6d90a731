// The bone's fragments, their poses, the mirror plane and the alignment of a
// fragment onto the mirrored other side, on shapes whose answers are known.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planning/fragments/fragment_poses.h"
#include "planning/fragments/fragments.h"
#include "planning/fragments/mirror_alignment.h"
#include "planning/fragments/mirror_plane.h"
#include "support/fragment_shapes.h"
#include "support/test_meshes.h"

namespace platefit {

namespace {

double degreesBetween(const glm::dvec3& a, const glm::dvec3& b)
{
    return std::acos(std::clamp(std::abs(glm::dot(glm::normalize(a), glm::normalize(b))), 0.0, 1.0)) * 180.0 /
           std::numbers::pi;
}

const RigidMotion kBlobPlaced = test::blobPlacement();

} // namespace

TEST_CASE("a bone's fragments are its connected pieces, the largest first")
{
    const TriMesh small = test::boxMesh({0, 0, 0}, {1, 2, 3});
    const TriMesh bone = test::joinedMesh(small, test::joinedMesh(test::boxMesh({10, 0, 0}, {14, 4, 4}),
                                                                  test::boxMesh({20, 0, 0}, {21, 1, 1})));
    const std::vector<Fragment> fragments = findFragments(bone);
    REQUIRE(fragments.size() == 3);
    // Three boxes of 12 triangles each: pieces of one size come in the order of their first triangle.
    CHECK(fragments[0].triangles.size() == 12);
    CHECK(fragments[0].volume == doctest::Approx(6.0));
    CHECK(fragments[1].volume == doctest::Approx(64.0));
    CHECK(fragments[2].volume == doctest::Approx(1.0));
    CHECK(fragments[1].box.min.x == doctest::Approx(10.0f));
    CHECK(fragments[1].box.max.z == doctest::Approx(4.0f));
    CHECK(fragmentOfTriangle(fragments, 13) == 1);
    CHECK(fragmentOfTriangle(fragments, 99) == -1);

    const TriMesh sphere = test::symmetricBlobMesh({}, 3);
    const TriMesh boneWithBlob = test::joinedMesh(small, sphere);
    const std::vector<Fragment> two = findFragments(boneWithBlob);
    REQUIRE(two.size() == 2);
    CHECK(two[0].triangles.size() == sphere.triangles.size()); // the largest first, though it comes second
    CHECK(two[0].triangles.front() == 12);
    const TriMesh piece = fragmentMesh(boneWithBlob, two[1]);
    CHECK(piece.triangles.size() == 12);
    CHECK(piece.positions.size() == 8);
}

TEST_CASE("a rigid motion goes to its row-major matrix and back; what is not rigid is refused")
{
    const RigidMotion motion = motionFromAngles({10.0, -20.0, 30.0}, {1.0, 2.0, 3.0}, {5.0, 6.0, 7.0});
    std::string problem;
    const auto back = motionOfRows(rowsOf(motion), problem);
    REQUIRE(back);
    CHECK(glm::length(back->apply(glm::dvec3(1, 2, 3)) - motion.apply(glm::dvec3(1, 2, 3))) < 1e-12);
    // The pivot stays put but for the translation.
    CHECK(glm::length(motion.apply(glm::dvec3(5, 6, 7)) - glm::dvec3(6, 8, 10)) < 1e-9);
    // Turning 30 degrees about z alone turns it by 30 degrees.
    CHECK(rotationDegrees(motionFromAngles({0, 0, 30}, {}, {})) == doctest::Approx(30.0));
    CHECK(rotationDegrees(then(motion, inverse(motion))) == doctest::Approx(0.0).epsilon(1e-6));

    Matrix4Rows scaled = rowsOf(RigidMotion{});
    scaled[0][0] = 2.0;
    CHECK_FALSE(motionOfRows(scaled, problem));
    CHECK(problem.find("not orthonormal") != std::string::npos);
    Matrix4Rows mirror = rowsOf(RigidMotion{});
    mirror[0][0] = -1.0;
    CHECK_FALSE(motionOfRows(mirror, problem));
    CHECK(problem.find("mirror image") != std::string::npos);
    Matrix4Rows lastRow = rowsOf(RigidMotion{});
    lastRow[3][0] = 1.0;
    CHECK_FALSE(motionOfRows(lastRow, problem));
    CHECK(problem.find("last row") != std::string::npos);
    Matrix4Rows far = rowsOf(RigidMotion{});
    far[1][3] = 1e7;
    CHECK_FALSE(motionOfRows(far, problem));
    CHECK(problem.find("translation") != std::string::npos);
    Matrix4Rows notANumber = rowsOf(RigidMotion{});
    notANumber[2][2] = std::nan("");
    CHECK_FALSE(motionOfRows(notANumber, problem));
    CHECK(problem.find("finite") != std::string::npos);
}

TEST_CASE("the mirror plane of a bone symmetric on purpose is found within 0.5 degrees and 0.3 mm")
{
    const TriMesh blob = test::symmetricBlobMesh(kBlobPlaced);
    const auto surface = Surface::build(std::make_shared<const TriMesh>(blob));
    REQUIRE(surface);
    const auto fit = findMirrorPlane(**surface);
    REQUIRE(fit);
    const glm::dvec3 trueNormal = kBlobPlaced.rotation * glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 truePoint = kBlobPlaced.translation;
    CHECK(degreesBetween(fit->plane.normal, trueNormal) < 0.5);
    CHECK(std::abs(glm::dot(truePoint - fit->plane.point, fit->plane.normal)) < 0.3);
    CHECK(fit->plane.normal.x > 0.0); // toward the patient's left
    // The guess alone was 5 degrees and 3 mm off: the registration did the work.
    CHECK(degreesBetween(glm::dvec3(1, 0, 0), trueNormal) > 4.9);
    MESSAGE("mirror plane: " << degreesBetween(fit->plane.normal, trueNormal) << " deg off, rms "
                             << fit->rmsMm << " mm, " << fit->iterations << " rounds");
}

TEST_CASE(
    "a fragment cut free, moved 4 mm and turned 8 degrees, is aligned back onto the mirror within 0.3 mm")
{
    const test::DisplacedBlob blob = test::displacedBlob();
    const std::vector<Fragment> fragments = findFragments(blob.home);
    REQUIRE(fragments.size() == 2);
    REQUIRE(blob.piece.size() > 500);
    const auto surface = Surface::build(std::make_shared<const TriMesh>(blob.home));
    REQUIRE(surface);
    const auto plane = findMirrorPlane(**surface);
    REQUIRE(plane);
    const auto aligned = alignToMirror(blob.displaced, fragments, 1, plane->plane);
    REQUIRE(aligned);

    // Every corner of the fragment, against where it was before it was displaced.
    const double rms = test::rmsFromHome(blob.home, blob.displaced, blob.piece, aligned->motion);
    CHECK(test::rmsFromHome(blob.home, blob.displaced, blob.piece) > 4.0);
    CHECK(rms < 0.3);
    CHECK(aligned->rmsMm < 0.3);
    CHECK(aligned->motionDeg == doctest::Approx(8.0).epsilon(0.05));
    MESSAGE("aligned fragment: " << rms << " mm rms from its place (registration rms " << aligned->rmsMm
                                 << " mm), moved " << aligned->motionMm << " mm, " << aligned->motionDeg
                                 << " deg, " << aligned->iterations << " rounds");
}

TEST_CASE("poses are checked against the bone's fragments and move only their own vertices")
{
    const TriMesh bone =
        test::joinedMesh(test::boxMesh({0, 0, 0}, {1, 1, 1}), test::boxMesh({5, 0, 0}, {6, 1, 1}));
    const std::vector<Fragment> fragments = findFragments(bone);
    REQUIRE(fragments.size() == 2);
    const RigidMotion shift{glm::dmat3(1.0), glm::dvec3(0.0, 0.0, 10.0)};
    const FragmentPose good{2, 12, shift};
    const auto moved = posedMesh(bone, fragments, std::span(&good, 1));
    REQUIRE(moved);
    for (const std::uint32_t t : fragments[1].triangles) {
        CHECK(moved->positions[moved->triangles[t].x].z >= 10.0f);
    }
    for (const std::uint32_t t : fragments[0].triangles) {
        CHECK(moved->positions[moved->triangles[t].x].z <= 1.0f);
    }
    const FragmentPose missing{3, 12, shift}, wrongCount{1, 11, shift};
    CHECK(posedMesh(bone, fragments, std::span(&missing, 1)).error().find("no fragment 3") !=
          std::string::npos);
    CHECK(posedMesh(bone, fragments, std::span(&wrongCount, 1)).error().find("11") != std::string::npos);
    const std::vector<FragmentPose> twice{good, good};
    CHECK(posedMesh(bone, fragments, twice).error().find("placed twice") != std::string::npos);
}

} // namespace platefit
