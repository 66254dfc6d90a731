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

Expected<Bone> reducedBone(const Bone& bone, std::span<const FragmentPose> poses)
{
    if (poses.empty()) {
        return bone;
    }
    auto mesh = posedMesh(bone.mesh(), findFragments(bone.mesh()), poses);
    if (!mesh) {
        return fail(mesh.error());
    }
    const Stopwatch clock;
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(*mesh)));
    if (!surface) {
        return fail(surface.error());
    }
    Bone reduced = bone;
    reduced.surface = *surface;
    reduced.bvhMs = clock.elapsedMs();
    return reduced;
}

} // namespace platefit
