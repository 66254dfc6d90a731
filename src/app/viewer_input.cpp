// The mouse in the 3D view. Pick mode (Alt held or the Pick toggle): a click
// sets the centre (across a fracture line near it), or adds a point to a line
// with the Fracture tool on; the wheel turns the plate, a green marker can be dragged
// over the bone. Those land on the outer surface (pickOuterAt: in a gap, at the
// level of the bone around it, never on bone seen through it). View mode:
// orbit, pan, zoom toward the cursor, double-click to centre the orbit on the
// first bone under the mouse. Every edit of the plan is one undo step.
#include <algorithm>
#include <cmath>
#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/viewer_app.h"

namespace platefit {

// No picking while a volume's threshold is being chosen.
bool ViewerApp::pickMode() const { return !m_threshold.choice() && (m_pickToggle || ImGui::GetIO().KeyAlt); }

std::optional<SurfaceHit> ViewerApp::pickAt(glm::vec2 pixel) const
{
    if (!m_state.hasBone() || m_boneMeshIsPreview) { // the surface shown is not the one planned on
        return std::nullopt;
    }
    return m_state.bone().surface->pick(m_camera.rayThroughPixel(pixel, glm::ivec2(m_view.z, m_view.w)));
}

Expected<OuterHit> ViewerApp::pickOuterAt(glm::vec2 pixel) const
{
    if (!m_state.hasBone() || m_boneMeshIsPreview) {
        return fail("");
    }
    return pickOuterSurface(*m_state.bone().surface,
                            m_camera.rayThroughPixel(pixel, glm::ivec2(m_view.z, m_view.w)),
                            0.5f * m_catalog->path().maxSpan);
}

std::optional<glm::vec3> ViewerApp::clickedPoint(glm::vec2 pixel)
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

std::vector<std::size_t> ViewerApp::visibleMarkers() const
{
    const PlateSlot& current = m_state.current();
    const auto& samples = current.geometry.baseline.samples;
    std::vector<std::size_t> shown;
    if (!current.placed || samples.empty()) {
        return shown;
    }
    glm::ivec2 viewport(m_view.z, m_view.w);
    glm::vec2 first(m_camera.project(samples.front().p, viewport));
    glm::vec2 last(m_camera.project(samples.back().p, viewport));
    float length = std::max(samples.back().s - samples.front().s, 1e-3f);
    float pixelsPerMm = glm::length(last - first) / length; // foreshortened: errs toward fewer markers
    float spacing = std::max(current.planned.accuracy, 1e-3f);
    float minimumGap = 12.0f * m_pixelScale; // pixels between neighbouring markers
    int stride =
        std::max(1, static_cast<int>(std::ceil(minimumGap / std::max(pixelsPerMm * spacing, 1e-3f))));
    for (std::size_t i = 0; i < samples.size(); ++i) {
        long step = std::lround(samples[i].s / spacing);
        if (step % stride == 0) {
            shown.push_back(i);
        }
    }
    // An edited marker's sample has its traced arc length, off the stride: it
    // is drawn anyway, or the dot being dragged would not be the one shown.
    for (std::size_t i : m_state.editedSamples()) {
        if (std::find(shown.begin(), shown.end(), i) == shown.end()) {
            shown.push_back(i);
        }
    }
    return shown;
}

int ViewerApp::markerUnder(glm::vec2 pixel) const
{
    const PlateSlot& current = m_state.current();
    if (!current.placed) {
        return -1;
    }
    float reach = 9.0f * m_pixelScale;
    float best = reach * reach;
    int found = -1;
    const auto& samples = current.geometry.baseline.samples;
    for (std::size_t i : visibleMarkers()) {
        glm::vec3 p = m_camera.project(samples[i].p, glm::ivec2(m_view.z, m_view.w));
        glm::vec2 d = glm::vec2(p) - pixel;
        if (p.z >= 0.0f && p.z <= 1.0f && glm::dot(d, d) < best) {
            best = glm::dot(d, d);
            found = static_cast<int>(i);
        }
    }
    return found;
}

std::string ViewerApp::mouseHint() const
{
    if (!m_state.hasBone()) {
        return "Open a bone surface to begin";
    }
    if (m_drag == Drag::Marker) {
        return "Dragging a baseline marker over the bone";
    }
    if (pickMode() && m_fractureTool) {
        return "Fracture: click the bone to add a point, Enter or double-click ends the line, Backspace "
               "removes a point";
    }
    if (pickMode()) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "Pick: click the bone to set the centre, wheel turns %.1f deg, drag a green marker",
                      m_wheelStep);
        return text;
    }
    return "View: drag orbits, Shift/middle drag pans, wheel zooms, double-click centres, Alt picks";
}

void ViewerApp::updateCursor(bool overView)
{
    ImGuiIO& io = ImGui::GetIO();
    if (overView && pickMode()) {
        io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
        glfwSetCursor(m_window, m_crossCursor);
    } else if (io.ConfigFlags & ImGuiConfigFlags_NoMouseCursorChange) {
        io.ConfigFlags &= ~ImGuiConfigFlags_NoMouseCursorChange;
        glfwSetCursor(m_window, nullptr);
    }
}

void ViewerApp::keyPressed(int key, int mods)
{
    if ((mods & GLFW_MOD_CONTROL) || key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER ||
        key == GLFW_KEY_ESCAPE || key == GLFW_KEY_BACKSPACE || key == GLFW_KEY_F || key == GLFW_KEY_G ||
        key == GLFW_KEY_HOME) {
        m_shortcuts.emplace_back(key, mods);
    }
}

void ViewerApp::leftPressed(glm::vec2 position, double seconds)
{
    // GNOME's double-click time (ImGui's 0.3 s is measured between frames), and ImGui's 6 px.
    constexpr double doubleClickSeconds = 0.4;
    constexpr float doubleClickPixels = 6.0f;
    const bool second = seconds - m_lastPress.seconds < doubleClickSeconds &&
                        glm::distance(position, m_lastPress.at) < doubleClickPixels;
    m_lastPress = second ? Press{} : Press{position, seconds}; // a third press starts anew
    ++m_presses.count;
    m_presses.doubled = m_presses.doubled || second;
}

void ViewerApp::handleKeys()
{
    std::vector<std::pair<int, int>> keys = std::exchange(m_shortcuts, {});
    // Ctrl+E, Ctrl+S, Enter, F... belong to the text field being edited; a prompt's buttons answer it.
    if (ImGui::GetIO().WantTextInput || m_askingToQuit || m_pendingOpen || m_restoreOffer) {
        return;
    }
    for (auto [key, mods] : keys) {
        const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
        switch (key) {
        case GLFW_KEY_ENTER:
        case GLFW_KEY_KP_ENTER:
            if (m_threshold.choice()) {
                acceptVolumeChoice(); // a CT volume's threshold window
            } else if (m_state.drawnLine()) {
                endFractureLine();
            }
            break;
        case GLFW_KEY_BACKSPACE:
            if (!ctrl && m_state.drawnLine()) {
                removeFracturePoint();
            }
            break;
        case GLFW_KEY_ESCAPE: cancelVolumeChoice(); break;
        case GLFW_KEY_F:
            if (!ctrl) {
                frameCurrentPlate();
            }
            break;
        case GLFW_KEY_G:
            if (!ctrl) {
                centreOnGap();
            }
            break;
        case GLFW_KEY_HOME:
            if (!ctrl) {
                viewAll();
            }
            break;
        default: break;
        }
        if (!ctrl) {
            continue;
        }
        switch (key) {
        case GLFW_KEY_E: exportPlates(); break; // quick export: the path in the Export field, no questions
        case GLFW_KEY_S: savePlan(); break;
        case GLFW_KEY_K: keepPlate(); break;
        case GLFW_KEY_Z: (mods & GLFW_MOD_SHIFT) ? redo() : undo(); break;
        case GLFW_KEY_Y: redo(); break;
        default: break;
        }
    }
}

void ViewerApp::handleViewInput()
{
    const Presses presses = std::exchange(m_presses, {});
    ImGuiIO& io = ImGui::GetIO();
    glm::ivec2 viewport(m_view.z, m_view.w);
    glm::vec2 pixel = glm::vec2(io.MousePos.x, io.MousePos.y) * m_pixelScale - glm::vec2(m_view.x, m_view.y);
    bool inside = pixel.x >= 0 && pixel.y >= 0 && pixel.x < viewport.x && pixel.y < viewport.y;
    bool over = inside && !io.WantCaptureMouse;
    updateCursor(over);
    if (!m_state.hasBone()) {
        return;
    }
    if (m_drag == Drag::Marker) {
        m_hoveredMarker = m_state.markerSample(m_dragS);
    } else {
        m_hoveredMarker = over && pickMode() && !m_fractureTool ? markerUnder(pixel) : -1;
    }

    if (over && m_drag == Drag::None) {
        if (ImGui::IsMouseDoubleClicked(0) && !pickMode()) {
            if (auto hit = pickAt(pixel)) {
                m_camera.setPivot(hit->point);
                report("orbit centred on the bone under the mouse");
            }
        } else if (presses.doubled && m_fractureTool && pickMode()) {
            // Its first press added the line's last point, in an earlier frame or in this one.
            if (presses.count > 1) {
                if (auto point = clickedPoint(pixel)) {
                    pickPoint(*point);
                }
            }
            endFractureLine();
        } else if (ImGui::IsMouseClicked(0) && pickMode()) {
            if (m_hoveredMarker >= 0) {
                m_drag = Drag::Marker;
                m_dragButton = 0;
                m_dragS = m_state.markerKey(static_cast<std::size_t>(m_hoveredMarker));
                m_history.begin(EditKind::MarkerDrag, m_state,
                                EditHistory::Clock::now()); // one step per drag
            } else if (auto point = clickedPoint(pixel)) {
                pickPoint(*point);
            }
        } else if (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(2)) {
            m_dragButton = ImGui::IsMouseClicked(0) ? 0 : 2;
            m_drag = m_dragButton == 2 || io.KeyShift ? Drag::Pan : Drag::Orbit;
        }
        m_lastMouse = pixel;
    }

    if (m_drag != Drag::None) {
        if (!ImGui::IsMouseDown(m_dragButton)) {
            if (m_drag == Drag::Marker) {
                m_history.end(m_state);
            }
            m_drag = Drag::None;
        } else if (pixel != m_lastMouse) {
            switch (m_drag) {
            case Drag::Orbit: m_camera.orbit(m_lastMouse, pixel, viewport); break;
            case Drag::Pan: m_camera.pan(m_lastMouse, pixel, viewport); break;
            case Drag::Marker:
                // A marker slides on the bone: over a gap, or where no outer surface is, it waits
                // where it was (the path spans the gap; bone seen through it is not under the plate).
                if (auto hit = pickOuterAt(pixel); hit && !hit->inGap) {
                    m_state.moveMarker(m_dragS, hit->point); // the baseline re-forms this frame
                }
                break;
            case Drag::None: break;
            }
        }
        m_lastMouse = pixel;
    }

    if (over && io.MouseWheel != 0.0f) {
        bool aiming = pickMode() || markerUnder(pixel) >= 0;
        if (!io.KeyCtrl && aiming && m_state.current().placed) {
            // A burst of notches is one undo step (EditHistory::burst); the baseline follows in this frame.
            recordEdit(EditKind::Turn, [&] { m_state.turn(io.MouseWheel * m_wheelStep); });
        } else {
            // Toward the bone under the cursor (or the point at the pivot's depth beside it): it stays put.
            auto hit = pickAt(pixel);
            m_camera.zoomToward(hit ? hit->point : m_camera.pointAtPivotDepth(pixel, viewport),
                                std::pow(1.15f, io.MouseWheel));
        }
    }
}

} // namespace platefit
