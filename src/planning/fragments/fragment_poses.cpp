#include "planning/fragments/fragment_poses.h"

#include <string>

#include "core/stopwatch.h"

namespace platefit {

Status checkPoses(const std::vector<Fragment>& fragments, std::span<const FragmentPose> poses)
{
    std::vector<bool> posed(fragments.size(), false);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const FragmentPose& pose = poses[i];
        const std::string where = "fragments[" + std::to_string(i) + "]: ";
        if (pose.number < 1 || pose.number > fragments.size()) {
            return fail(where + "the bone has no fragment " + std::to_string(pose.number) + " (it has " +
                        std::to_string(fragments.size()) + ")");
        }
        const std::size_t triangles = fragments[pose.number - 1].triangles.size();
        if (triangles != pose.triangles) {
            return fail(where + "fragment " + std::to_string(pose.number) + " of the bone has " +
                        std::to_string(triangles) + " triangles, the plan's " +
                        std::to_string(pose.triangles) + ": the bone is not the one the plan was made on");
        }
        if (posed[pose.number - 1]) {
            return fail(where + "fragment " + std::to_string(pose.number) + " is placed twice");
        }
        posed[pose.number - 1] = true;
    }
    return Done{};
}

Expected<TriMesh> posedMesh(const TriMesh& mesh, const std::vector<Fragment>& fragments,
                            std::span<const FragmentPose> poses)
{
    if (Status checked = checkPoses(fragments, poses); !checked) {
        return fail(checked.error());
    }
    TriMesh posed = mesh;
    const bool withNormals = mesh.normals.size() == mesh.positions.size();
    std::vector<bool> moved(mesh.positions.size(), false);
    for (const FragmentPose& pose : poses) {
        for (const std::uint32_t t : fragments[pose.number - 1].triangles) {
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.triangles[t][k];
                if (!moved[v]) {
                    moved[v] = true;
                    posed.positions[v] = pose.motion.apply(mesh.positions[v]);
                    if (withNormals) {
                        posed.normals[v] = pose.motion.turn(mesh.normals[v]);
                    }
                }
            }
        }
    }
    return posed;
}

Expected<std::shared_ptr<const Surface>> posedSurface(const Surface& surface,
                                                      const std::vector<Fragment>& fragments,
                                                      std::span<const FragmentPose> poses)
{
    if (Status checked = checkPoses(fragments, poses); !checked) {
        return fail(checked.error());
    }
    std::vector<glm::dmat4> placements(fragments.size(), glm::dmat4(1.0));
    for (const FragmentPose& pose : poses) {
        placements[pose.number - 1] = matrixOf(pose.motion);
    }
    if (surface.pieceCount() > 0) {
        return surface.placed(placements);
    }
    std::vector<std::vector<std::uint32_t>> pieces;
    pieces.reserve(fragments.size());
    for (const Fragment& fragment : fragments) {
        pieces.push_back(fragment.triangles);
    }
    return Surface::buildInPieces(surface.sharedMesh(), std::move(pieces), placements);
}

Expected<Bone> reducedBone(const Bone& bone, std::span<const FragmentPose> poses)
{
    if (poses.empty()) {
        return bone;
    }
    const std::vector<Fragment> fragments = findFragments(bone.mesh());
    const Stopwatch clock;
    auto surface = posedSurface(*bone.surface, fragments, poses);
    if (!surface) {
        return fail(surface.error());
    }
    Bone reduced = bone;
    reduced.surface = *surface;
    reduced.bvhMs = clock.elapsedMs();
    return reduced;
}

} // namespace platefit
