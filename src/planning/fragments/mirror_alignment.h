// Align to mirror: a fragment registered rigidly onto the mirror image of the
// bone's other side (every other fragment where it stands, mirrored across the
// mid-sagittal plane), from where the fragment stands now.
#pragma once

#include <cstddef>
#include <vector>

#include "core/expected.h"
#include "planning/fragments/fragments.h"
#include "planning/fragments/mirror_plane.h"
#include "planning/fragments/rigid_motion.h"

namespace platefit {

struct MirrorAlignment {
    RigidMotion motion;     // from where the fragment stands to where it goes
    double rmsMm = 0.0;     // of the aligned fragment to the mirror (the pairs kept)
    double motionMm = 0.0;  // how far its centre moves
    double motionDeg = 0.0; // how far it turns
    int iterations = 0;
    std::size_t pairs = 0; // points of the fragment paired with the mirror
};

// mesh: the bone with its fragments where they stand (posedMesh); fragments as
// findFragments numbers them; `selected` an index into them. Fails when the
// bone has no other fragment to mirror, or too few of the fragment's points
// find the mirror near them (it is too far from its place, or on the midline).
Expected<MirrorAlignment> alignToMirror(const TriMesh& mesh, const std::vector<Fragment>& fragments,
                                        std::size_t selected, const MirrorPlane& plane);

} // namespace platefit
