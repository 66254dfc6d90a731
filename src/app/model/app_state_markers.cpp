// The current plate's dragged markers: a straight plate's baseline markers
// (keyed by the arc length they were dragged from) and a shaped plate's arm
// ends (keyed by their hole). Each is a point on the bone its path is traced
// through; moving or turning the plate drops them (app_state.cpp).
#include <algorithm>
#include <cmath>

#include "app/model/app_state.h"

namespace platefit {

void AppState::moveMarker(float s, const glm::vec3& position)
{
    const PlateSpec* spec = currentSpec();
    if (!m_current.placed || spec == nullptr || !spec->straight()) {
        return;
    }
    auto& markers = m_current.planned.markers;
    auto same = std::find_if(markers.begin(), markers.end(),
                             [s](const EditedMarker& m) { return std::abs(m.s - s) < 1e-3f; });
    if (same != markers.end()) {
        same->position = position;
    } else {
        markers.push_back({s, position});
    }
    edited(m_current);
}

void AppState::moveArmMarker(int hole, const glm::vec3& position)
{
    const PlateSpec* spec = currentSpec();
    if (!m_current.placed || spec == nullptr || spec->straight()) {
        return;
    }
    const std::vector<int> ends = armEndHoles(spec->layout);
    if (std::find(ends.begin(), ends.end(), hole) == ends.end()) {
        return;
    }
    auto& markers = m_current.planned.armMarkers;
    auto same =
        std::find_if(markers.begin(), markers.end(), [hole](const ArmMarker& m) { return m.hole == hole; });
    if (same != markers.end()) {
        same->position = position;
    } else {
        markers.push_back({hole, position});
    }
    edited(m_current);
}

std::vector<ArmMarker> AppState::armMarkers() const
{
    std::vector<ArmMarker> shown;
    const PlateSpec* spec = currentSpec();
    if (!m_current.placed || spec == nullptr || spec->straight()) {
        return shown;
    }
    const Implant* implant = m_current.implant.get();
    const bool ofThisPlate = implant != nullptr && implant->rings.size() == spec->layout.holes.size();
    for (const int hole : armEndHoles(spec->layout)) {
        const auto& edited = m_current.planned.armMarkers;
        const auto dragged =
            std::find_if(edited.begin(), edited.end(), [hole](const ArmMarker& m) { return m.hole == hole; });
        if (dragged != edited.end()) {
            shown.push_back(*dragged);
        } else if (ofThisPlate) {
            shown.push_back({hole, implant->rings[std::size_t(hole)].centre});
        }
    }
    return shown;
}

namespace {

// The baseline sample that the walk put on an edited marker (it ends exactly
// on the marker's surface point); -1 when the walk did not reach it.
int sampleAt(const std::vector<BaselineSample>& samples, const glm::vec3& position)
{
    constexpr float reach = 1e-2f; // mm: the walk snaps to the closest surface point
    int found = -1;
    float best = reach * reach;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        glm::vec3 d = samples[i].p - position;
        if (glm::dot(d, d) <= best) {
            best = glm::dot(d, d);
            found = static_cast<int>(i);
        }
    }
    return found;
}

} // namespace

float AppState::markerKey(std::size_t sample) const
{
    const auto& samples = m_current.geometry.baseline.samples;
    for (const EditedMarker& marker : m_current.planned.markers) {
        if (sampleAt(samples, marker.position) == static_cast<int>(sample)) {
            return marker.s;
        }
    }
    return samples.at(sample).s;
}

std::vector<std::size_t> AppState::editedSamples() const
{
    std::vector<std::size_t> found;
    for (const EditedMarker& marker : m_current.planned.markers) {
        if (int i = sampleAt(m_current.geometry.baseline.samples, marker.position); i >= 0) {
            found.push_back(static_cast<std::size_t>(i));
        }
    }
    return found;
}

bool AppState::hasEditedMarkers() const
{
    return !m_current.planned.markers.empty() || !m_current.planned.armMarkers.empty();
}

void AppState::resetMarkers()
{
    if (!hasEditedMarkers()) {
        return;
    }
    m_current.planned.markers.clear();
    m_current.planned.armMarkers.clear();
    edited(m_current);
}

} // namespace platefit
