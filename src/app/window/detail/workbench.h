// What the viewer's tools share: the plan being edited with its undo history,
// the 3D view's camera, the bone shown, and the status line. The viewer owns
// one; every tool holds a reference to it and keeps only its own state.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/model/app_state.h"
#include "app/model/edit_history.h"
#include "app/window/detail/bone_view.h"
#include "app/window/detail/status_line.h"
#include "app/window/detail/view_camera.h"
#include "planning/bone/outer_pick.h"

namespace platefit {

struct Workbench {
    explicit Workbench(std::shared_ptr<const Catalog> sharedCatalog)
        : catalog(sharedCatalog), state(std::move(sharedCatalog))
    {
    }

    std::shared_ptr<const Catalog> catalog;
    AppState state;
    EditHistory history;
    ViewCamera view;
    BoneView boneView;
    bool boneMeshIsPreview = false; // boneView shows a surface that is not state's bone
    StatusLine status;

    void report(const std::string& message, bool error = false) { status.report(message, error); }
    void reportOpened(const std::string& message, const std::string& planWarning = "")
    {
        status.reportOpened(state.bone(), message, planWarning);
    }
    // An edit of the plan as one undo step (see EditHistory::edit).
    template <class Change> void recordEdit(EditKind kind, Change&& change)
    {
        history.edit(kind, state, EditHistory::Clock::now(), [&](AppState&) { change(); });
    }

    // The first bone under the pixel (the orbit's centre, the zoom's target).
    std::optional<SurfaceHit> pickAt(glm::vec2 pixel) const;
    // The outer surface under the pixel (pickOuterSurface): where a click places
    // or drags; in a gap, at the level of the bone around it. Empty, with the
    // reason, where there is none (or no bone planned on: nothing to say).
    Expected<OuterHit> pickOuterAt(glm::vec2 pixel) const;
    // pickOuterAt for a click: the point, or the reason in red on the status line.
    std::optional<glm::vec3> clickedPoint(glm::vec2 pixel);

    void showBoneMesh(std::shared_ptr<const TriMesh> mesh, BoneView::Prepare prepare = BoneView::Prepare::Later,
                      Faces asIs = Faces::TwoSided);
    void applyView(StartView start) { view.applyView(start, boneView.bounds()); }
    void viewAll() { view.viewAll(boneView.bounds()); }
    void frameCurrentPlate();
};

} // namespace platefit
