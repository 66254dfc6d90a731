// Where a plan puts the bone's fragments: each moved fragment by its number
// (as findFragments numbers them, from 1) and its triangle count (so a plan
// opened on another bone is refused, not applied to the wrong piece), with
// the rigid motion from where the scan has it to where it goes. The reduced
// bone is the bone with every fragment in its place: plates are planned,
// fitted and exported on it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/expected.h"
#include "planning/bone/bone.h"
#include "planning/fragments/fragments.h"
#include "planning/fragments/rigid_motion.h"

namespace platefit {

struct FragmentPose {
    std::uint32_t number = 1;    // from 1, the largest piece
    std::uint32_t triangles = 0; // the piece's, as it was when moved
    RigidMotion motion;          // from the scan's place to the planned one
    // The RMS distance to the mirror image of the rest of the bone of the
    // alignment that put it here (mirror_alignment.h); none when placed by hand.
    std::optional<double> alignedRmsMm = std::nullopt;

    bool operator==(const FragmentPose&) const = default;
};

// Each pose's fragment exists and has its recorded triangles, and no fragment
// is posed twice; the message names the pose ("fragments[1]: ...").
Status checkPoses(const std::vector<Fragment>& fragments, std::span<const FragmentPose> poses);

// The bone's mesh with each posed fragment moved (positions and normals);
// triangles keep their indices, so a triangle's fragment is the same.
Expected<TriMesh> posedMesh(const TriMesh& mesh, const std::vector<Fragment>& fragments,
                            std::span<const FragmentPose> poses);

// The bone's surface with its fragments posed, built in pieces (a BVH per
// fragment under one scene of instances, Surface::buildInPieces) so that
// posing them again builds no BVH. `surface` is the bone as scanned (built
// whole: its pieces are built), or a surface this made for these fragments
// (its built pieces are placed anew, in microseconds; the mesh is copied).
Expected<std::shared_ptr<const Surface>> posedSurface(const Surface& surface,
                                                      const std::vector<Fragment>& fragments,
                                                      std::span<const FragmentPose> poses);

// The bone with its fragments posed: the same source and hash (the plan's bone
// is still the scan), its surface posedSurface's. No poses: the bone itself.
Expected<Bone> reducedBone(const Bone& bone, std::span<const FragmentPose> poses);

} // namespace platefit
