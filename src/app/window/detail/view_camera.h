// The camera of the 3D view and the view's rectangle in the window: where a
// mouse position falls in it, the view presets, and framing the bone or some
// plates. Everything that turns a pixel into a ray or a point into a pixel
// goes through here.
#pragma once

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "app/model/app_state.h"
#include "app/window/viewer_options.h"
#include "render/camera.h"

namespace platefit {

class ViewCamera {
public:
    // The panel, status line and 3D view rectangles for this framebuffer size.
    void layout(glm::ivec2 framebuffer, glm::ivec2 window);
    // The 3D view's rectangle in framebuffer pixels (x, y from the top-left, w, h).
    const glm::ivec4& rect() const { return m_rect; }
    glm::ivec2 size() const { return {m_rect.z, m_rect.w}; }
    float pixelScale() const { return m_pixelScale; } // framebuffer pixels per window coordinate
    // A mouse position (window coordinates) as a pixel of the 3D view.
    glm::vec2 pixelOf(glm::vec2 mouse) const;
    bool contains(glm::vec2 pixel) const;
    float aspect() const;

    Camera& camera() { return m_camera; }
    const Camera& camera() const { return m_camera; }
    // The camera distance of View all: the Zoom slider's 1x.
    float frameDistance() const { return m_frameDistance; }

    // A preset direction, the bone (these bounds) filling the view.
    void applyView(StartView view, const std::optional<Box>& bone);
    void viewAll(const std::optional<Box>& bone);
    // Centres and fits these plates in the view (the orientation stays); false when none is placed.
    bool framePlates(const std::vector<const PlateSlot*>& plates);

private:
    Camera m_camera;
    glm::ivec4 m_rect{0};
    float m_pixelScale = 1.0f;
    float m_frameDistance = 100.0f;
};

} // namespace platefit
