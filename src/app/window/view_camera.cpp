// The 3D view's camera and rectangle (see view_camera.h).
#include "app/window/detail/view_camera.h"

#include <algorithm>

namespace platefit {

void ViewCamera::layout(glm::ivec2 framebuffer, glm::ivec2 window)
{
    constexpr float panelWidth = 340.0f;
    constexpr float statusHeight = 30.0f;
    m_pixelScale = window.x > 0 ? static_cast<float>(framebuffer.x) / static_cast<float>(window.x) : 1.0f;
    int x = static_cast<int>(panelWidth * m_pixelScale);
    int bottom = static_cast<int>(statusHeight * m_pixelScale);
    m_rect = glm::ivec4(x, 0, std::max(1, framebuffer.x - x), std::max(1, framebuffer.y - bottom));
}

glm::vec2 ViewCamera::pixelOf(glm::vec2 mouse) const
{
    return mouse * m_pixelScale - glm::vec2(m_rect.x, m_rect.y);
}

bool ViewCamera::contains(glm::vec2 pixel) const
{
    return pixel.x >= 0 && pixel.y >= 0 && pixel.x < m_rect.z && pixel.y < m_rect.w;
}

float ViewCamera::aspect() const
{
    return static_cast<float>(std::max(1, m_rect.z)) / static_cast<float>(std::max(1, m_rect.w));
}

void ViewCamera::applyView(StartView view, const std::optional<Box>& bone)
{
    switch (view) {
    case StartView::All:
    case StartView::Anterior:
    case StartView::Posterior: m_camera.setPreset(ViewPreset::Coronal); break;
    case StartView::Left:
    case StartView::Right: m_camera.setPreset(ViewPreset::Sagittal); break;
    case StartView::Superior:
    case StartView::Inferior: m_camera.setPreset(ViewPreset::Axial); break;
    }
    if (view == StartView::Posterior || view == StartView::Right || view == StartView::Inferior) {
        m_camera.opposite();
    }
    viewAll(bone);
}

void ViewCamera::viewAll(const std::optional<Box>& bone)
{
    if (bone) {
        m_camera.frame(*bone, aspect());
        m_frameDistance = m_camera.distance();
    }
}

bool ViewCamera::framePlates(const std::vector<const PlateSlot*>& plates)
{
    std::optional<Box> box;
    auto add = [&box](const glm::vec3& p) {
        box = box ? Box{glm::min(box->min, p), glm::max(box->max, p)} : Box{p, p};
    };
    for (const PlateSlot* slot : plates) {
        if (!slot->placed) {
            continue;
        }
        for (const BaselineSample& sample : slot->geometry.baseline.samples) {
            add(sample.p);
        }
        if (slot->implant) {
            for (const glm::vec3& p : slot->implant->shell.positions) {
                add(p);
            }
        }
    }
    if (!box) {
        return false;
    }
    // Some bone around it: a plate's fit is judged against what surrounds it.
    const float margin = std::max(10.0f, 0.25f * box->diagonal());
    box->min -= glm::vec3(margin);
    box->max += glm::vec3(margin);
    m_camera.focus(*box, aspect());
    return true;
}

} // namespace platefit
