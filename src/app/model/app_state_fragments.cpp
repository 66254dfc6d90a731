// The bone's fragments in the viewer's plan: moved by hand or onto the mirror
// image of the rest (see app_state.h).
#include "app/model/app_state.h"

#include <algorithm>

#include "core/stopwatch.h"

namespace platefit {

const std::vector<Fragment>& AppState::fragments() const
{
    const std::size_t triangles = m_bone.surface ? m_bone.mesh().triangles.size() : 0;
    if (m_fragmentCache.source != m_bone.source || m_fragmentCache.hash != m_bone.hash ||
        m_fragmentCache.triangles != triangles) {
        m_fragmentCache = {m_bone.source, m_bone.hash, triangles,
                           m_bone.surface ? findFragments(m_bone.mesh()) : std::vector<Fragment>{},
                           std::nullopt};
    }
    return m_fragmentCache.pieces;
}

Status AppState::moveFragment(std::size_t index, const RigidMotion& motion)
{
    const std::vector<Fragment>& pieces = fragments();
    if (index >= pieces.size()) {
        return fail("the bone has no fragment " + std::to_string(index + 1));
    }
    const FragmentPose step{std::uint32_t(index + 1), std::uint32_t(pieces[index].triangles.size()), motion};
    auto moved = posedMesh(m_bone.mesh(), pieces, std::span(&step, 1));
    if (!moved) {
        return fail(moved.error());
    }
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(*moved)));
    if (!surface) {
        return fail(surface.error());
    }
    const auto pose = std::find_if(m_fragments.begin(), m_fragments.end(),
                                   [&](const FragmentPose& p) { return p.number == step.number; });
    if (pose == m_fragments.end()) {
        m_fragments.push_back(step);
    } else {
        pose->motion = then(pose->motion, motion);
    }
    std::erase_if(m_fragments, [](const FragmentPose& p) { return p.motion.isIdentity(); });
    m_bone.surface = *surface;
    // The plates stay where they were put and are laid on the bone as it is now.
    if (m_current.placed) {
        edited(m_current);
    }
    for (PlateSlot& slot : m_kept) {
        edited(slot);
    }
    planChanged();
    return Done{};
}

Status AppState::resetFragment(std::size_t index)
{
    const auto pose = std::find_if(m_fragments.begin(), m_fragments.end(),
                                   [&](const FragmentPose& p) { return p.number == index + 1; });
    if (pose == m_fragments.end()) {
        return Done{}; // where it was scanned already
    }
    if (Status moved = moveFragment(index, inverse(pose->motion)); !moved) {
        return moved;
    }
    // Rounding leaves the motion a hair from none: it is none.
    std::erase_if(m_fragments, [&](const FragmentPose& p) { return p.number == index + 1; });
    return Done{};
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
    if (Status moved = moveFragment(index, aligned->motion); !moved) {
        return fail(moved.error());
    }
    return aligned;
}

} // namespace platefit
