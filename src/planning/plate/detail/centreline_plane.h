// The plate's centreline in the plane it bends in, and back: its lateral axis
// is carried along it from the plate's middle by projection (a frame that
// turns with the centreline's bending only, without the bone's twist), the
// centreline is developed with that frame (section_plane.h), and a place of
// the plane is carried back onto the bone by the frame of the centreline
// point nearest it.
#pragma once

#include <vector>

#include "planning/plate/baseline.h"
#include "planning/plate/detail/plane_curve.h"
#include "planning/plate/detail/section_plane.h"

namespace platefit {

// A place of the section plane by the centreline point nearest it.
struct CentrelineFrame {
    glm::vec2 foot{0.0f}, along{1.0f, 0.0f};
    glm::vec3 footPoint{0.0f}, tangent{1.0f, 0.0f, 0.0f}, normal{0.0f, 0.0f, 1.0f};
    glm::vec3 boneNormal{0.0f, 0.0f, 1.0f}; // the bone's there (with its twist)
    float sigma = 0.0f;

    glm::vec2 up() const { return leftOf(along); }
    glm::vec3 mapVector(const glm::vec2& v) const
    {
        return glm::dot(v, along) * tangent + glm::dot(v, up()) * normal;
    }
    glm::vec3 mapPoint(const glm::vec2& y) const { return footPoint + mapVector(y - foot); }
};

class CentrelinePlane {
public:
    // Places are carried back by the centreline closed again by a circle of
    // `mapRadius` (the curve the plate's chain follows): across a notch in the
    // centreline they take the frames of its rims, blended, not those of its
    // walls, so a plate standing over it keeps its shape.
    CentrelinePlane(const std::vector<CentrelinePoint>& centreline, float middle, float mapRadius);

    const DevelopedCurve& curve() const { return m_curve; }
    const std::vector<float>& sigma() const { return m_sigma; }

    CentrelineFrame frameNear(const glm::vec2& y) const;
    // The heading in the plane of the centreline's chord over a mm about arc length sigma.
    float headingAt(float sigma) const;

private:
    // A point of the curve places are carried back by, with its 3D frame.
    struct MapPoint {
        glm::vec2 q{0.0f};
        glm::vec3 p{0.0f}, t{1.0f, 0.0f, 0.0f}, n{0.0f, 0.0f, 1.0f};
        glm::vec3 boneNormal{0.0f, 0.0f, 1.0f};
        float sigma = 0.0f;
    };
    MapPoint onCurve(std::size_t k) const;
    std::vector<MapPoint> mapCurve(float radius) const;

    const std::vector<CentrelinePoint>& m_centreline;
    std::vector<glm::vec3> m_normals;
    std::vector<float> m_sigma;
    DevelopedCurve m_curve;
    PlaneCurve m_plane;
    std::vector<MapPoint> m_map;
};

} // namespace platefit
