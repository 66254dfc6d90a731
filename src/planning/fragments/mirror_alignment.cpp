#include "planning/fragments/mirror_alignment.h"

#include <string>

#include "mesh/tri_mesh.h"
#include "planning/bone/surface.h"
#include "planning/fragments/detail/surface_icp.h"
#include "planning/fragments/detail/surface_samples.h"

namespace platefit {

namespace {

// Points of the fragment registered: a 20 000-triangle fragment has 10 000
// vertices; every third holds its shape at the speed asked for (0.5 s).
constexpr std::size_t kFragmentSamples = 4000;

// The mesh of every fragment but one.
TriMesh otherFragments(const TriMesh& mesh, const std::vector<Fragment>& fragments, std::size_t left)
{
    Fragment rest;
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        if (i != left) {
            rest.triangles.insert(rest.triangles.end(), fragments[i].triangles.begin(),
                                  fragments[i].triangles.end());
        }
    }
    return fragmentMesh(mesh, rest);
}

} // namespace

Expected<MirrorAlignment> alignToMirror(const TriMesh& mesh, const std::vector<Fragment>& fragments,
                                        std::size_t selected, const MirrorPlane& plane)
{
    if (selected >= fragments.size()) {
        return fail("the bone has no fragment " + std::to_string(selected + 1));
    }
    if (fragments.size() < 2) {
        return fail("the bone is one piece: there is no other side to mirror onto fragment 1");
    }
    auto mirror = Surface::build(
        std::make_shared<const TriMesh>(mirroredMesh(otherFragments(mesh, fragments, selected), plane)));
    if (!mirror) {
        return fail(mirror.error());
    }
    TriMesh piece = fragmentMesh(mesh, fragments[selected]);
    if (piece.normals.size() != piece.positions.size()) {
        computeVertexNormals(piece);
    }
    const detail::SurfaceSamples samples = detail::strideSamples(piece, kFragmentSamples);
    const detail::IcpResult fit = detail::registerToSurface(samples.points, samples.normals, **mirror, {});
    if (fit.pairs < samples.points.size() / 3) {
        return fail("fragment " + std::to_string(selected + 1) + " found the mirror image near only " +
                    std::to_string(fit.pairs) + " of its " + std::to_string(samples.points.size()) +
                    " points: move it nearer its place first");
    }
    // Where the fragment stands now (mesh has it posed): its points' mean.
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : samples.points) {
        centre += p;
    }
    centre /= double(samples.points.size());
    return MirrorAlignment{fit.motion,
                           fit.rmsMm,
                           shiftOf(fit.motion, centre),
                           rotationDegrees(fit.motion),
                           fit.iterations,
                           fit.pairs};
}

} // namespace platefit
