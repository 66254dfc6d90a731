// The bone's mid-sagittal plane, found once per bone (see app_state.h).
#include "app/model/app_state.h"

namespace platefit {

std::optional<MirrorPlane> AppState::knownMirrorPlane() const
{
    fragments(); // a bone of its own forgets the plane of the last
    return m_fragmentCache.plane;
}

Expected<MirrorPlane> AppState::mirrorPlane()
{
    if (const std::optional<MirrorPlane> known = knownMirrorPlane()) {
        return *known;
    }
    if (!hasBone()) {
        return fail("no bone to find the mirror plane of");
    }
    auto found = findMirrorPlane(*m_bone.surface);
    if (!found) {
        return fail(found.error());
    }
    m_fragmentCache.plane = found->plane;
    return found->plane;
}

} // namespace platefit
