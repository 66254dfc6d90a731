// The bone's fragments in the viewer's plan: moved by hand or onto the mirror
// image of the rest (see app_state.h).
#include "app/model/app_state.h"

#include <algorithm>

#include "core/stopwatch.h"

namespace platefit {

namespace {

// The poses with fragment `index` moved further by `motion`, recorded as
// aligned to the mirror with that RMS, or as placed by hand (none); a fragment
// moved back where it was scanned has no pose.
std::vector<FragmentPose> movedOnce(std::vector<FragmentPose> poses, const std::vector<Fragment>& pieces,
                                    std::size_t index, const RigidMotion& motion, std::optional<double> rmsMm)
{
    const auto pose = std::find_if(poses.begin(), poses.end(),
                                   [&](const FragmentPose& p) { return p.number == index + 1; });
    if (pose == poses.end()) {
        poses.push_back({std::uint32_t(index + 1), std::uint32_t(pieces[index].triangles.size()), motion, rmsMm});
    } else {
        pose->motion = then(pose->motion, motion);
        pose->alignedRmsMm = rmsMm;
    }
    std::erase_if(poses, [](const FragmentPose& p) { return p.motion.isIdentity(); });
    return poses;
}

} // namespace

const std::vector<Fragment>& AppState::fragments() const
{
    const std::size_t triangles = m_bone.surface ? m_bone.mesh().triangles.size() : 0;
    if (m_fragmentCache.source != m_bone.source || m_fragmentCache.hash != m_bone.hash ||
        m_fragmentCache.triangles != triangles) {
        m_fragmentCache = {m_bone.source, m_bone.hash, triangles,
                           m_bone.surface ? findFragments(m_bone.mesh()) : std::vector<Fragment>{},
                           std::nullopt, nullptr};
        // A plan opened with its fragments moved: the pieces where they were scanned.
        for (const FragmentPose& pose : m_fragments) {
            if (pose.number <= m_fragmentCache.pieces.size()) {
                Fragment& piece = m_fragmentCache.pieces[pose.number - 1];
                const RigidMotion back = inverse(pose.motion);
                piece.centre = back.apply(piece.centre);
                piece.box = Box::none();
                const TriMesh& mesh = m_bone.mesh();
                for (const std::uint32_t t : piece.triangles) {
                    for (int k = 0; k < 3; ++k) {
                        piece.box.include(back.apply(mesh.positions[mesh.triangles[t][k]]));
                    }
                }
            }
        }
    }
    return m_fragmentCache.pieces;
}

const std::shared_ptr<const std::vector<std::uint32_t>>& AppState::fragmentNumbersOfBone() const
{
    const std::vector<Fragment>& pieces = fragments();
    if (!m_fragmentCache.numbers) {
        const std::size_t triangles = m_bone.surface ? m_bone.mesh().triangles.size() : 0;
        m_fragmentCache.numbers =
            std::make_shared<const std::vector<std::uint32_t>>(fragmentNumbers(pieces, triangles));
    }
    return m_fragmentCache.numbers;
}

Status AppState::moveFragment(std::size_t index, const RigidMotion& motion)
{
    if (index >= fragments().size()) {
        return fail("the bone has no fragment " + std::to_string(index + 1));
    }
    return poseFragments(movedOnce(m_fragments, fragments(), index, motion, std::nullopt));
}

Status AppState::resetFragment(std::size_t index)
{
    std::vector<FragmentPose> poses = m_fragments;
    if (std::erase_if(poses, [&](const FragmentPose& p) { return p.number == index + 1; }) == 0) {
        return Done{}; // where it was scanned already
    }
    return poseFragments(std::move(poses));
}

Status AppState::poseFragments(std::vector<FragmentPose> poses)
{
    // The first pose builds the fragments' BVHs; every later one only places them.
    auto surface = posedSurface(*m_bone.surface, fragments(), poses);
    if (!surface) {
        return fail(surface.error());
    }
    m_bone.surface = *surface;
    m_fragments = std::move(poses);
    relayPlates();
    planChanged();
    return Done{};
}

void AppState::relayPlates()
{
    if (m_current.placed) {
        edited(m_current);
    }
    for (PlateSlot& slot : m_kept) {
        edited(slot);
    }
}

Expected<MirrorAlignment> AppState::alignFragmentToMirror(std::size_t index)
{
    const std::vector<Fragment>& pieces = fragments();
    if (index >= pieces.size()) {
        return fail("the bone has no fragment " + std::to_string(index + 1));
    }
    const auto plane = mirrorPlane();
    if (!plane) {
        return fail(plane.error());
    }
    auto aligned = alignToMirror(m_bone.mesh(), pieces, index, *plane);
    if (!aligned) {
        return aligned;
    }
    if (Status moved = poseFragments(movedOnce(m_fragments, pieces, index, aligned->motion, aligned->rmsMm));
        !moved) {
        return fail(moved.error());
    }
    return aligned;
}

} // namespace platefit
