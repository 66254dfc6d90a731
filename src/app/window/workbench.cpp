// Picking on the bone and framing the current plate (see workbench.h).
#include "app/window/detail/workbench.h"

namespace platefit {

std::optional<SurfaceHit> Workbench::pickAt(glm::vec2 pixel) const
{
    if (!state.hasBone() || boneMeshIsPreview) { // the surface shown is not the one planned on
        return std::nullopt;
    }
    return state.bone().surface->pick(view.camera().rayThroughPixel(pixel, view.size()));
}

Expected<OuterHit> Workbench::pickOuterAt(glm::vec2 pixel) const
{
    if (!state.hasBone() || boneMeshIsPreview) {
        return fail("");
    }
    return pickOuterSurface(*state.bone().surface, view.camera().rayThroughPixel(pixel, view.size()),
                            0.5f * catalog->path().maxSpan);
}

std::optional<glm::vec3> Workbench::clickedPoint(glm::vec2 pixel)
{
    auto hit = pickOuterAt(pixel);
    if (!hit) {
        if (!hit.error().empty()) {
            report(hit.error() + ": nothing changed", true);
        }
        return std::nullopt;
    }
    return hit->point;
}

void Workbench::showBoneMesh(std::shared_ptr<const TriMesh> mesh, BoneView::Prepare prepare, Faces asIs)
{
    if (Status s = boneView.show(std::move(mesh), prepare, asIs); !s) {
        report(s.error(), true);
    }
}

void Workbench::frameCurrentPlate()
{
    if (!view.framePlates({&state.current()})) {
        report("no plate to frame: Alt+click on the bone to place one");
    }
}

} // namespace platefit
