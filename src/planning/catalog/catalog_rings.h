// Ring elements made from the catalog's dimensions: the geometry that
// platefit_ring_generator writes into rings/, the elements a shaped plate's
// layout is made of (a ring per hole, a node per junction without a hole),
// and the check that a plate's dimensions are those its rings were made with.
#pragma once

#include <string>
#include <vector>

#include "planning/catalog/catalog.h"

namespace platefit {

struct RingDimensions {
    float thickness = 0.0f;
    float outerDiameter = 0.0f;
    float holeDiameter = 0.0f;
    float countersinkDiameter = 0.0f;
    float barWidth = 0.0f;

    bool operator==(const RingDimensions&) const = default;
};

RingDimensions ringDimensions(const PlateSpec& plate);

// The dimensions all plates share; one ring set serves the whole catalog, so
// plates that disagree are an error.
Expected<RingDimensions> sharedRingDimensions(const std::vector<PlateSpec>& plates);

// A watertight ring (screw hole, countersink, rim) with a tab per port, each
// port along a local axis in the XZ plane. Each port loop is ordered as the
// missing end face would be, seen from outside.
Expected<RingElement> generateRing(const RingDimensions& dimensions, const std::vector<glm::vec3>& portAxes);

// A junction without a screw hole: the same rim and tabs as a ring, its top
// and bottom closed.
Expected<RingElement> generateNode(const RingDimensions& dimensions, const std::vector<glm::vec3>& portAxes);

// The smallest angle (radians) two ports of one element may be apart: their
// tabs (2 asin(bar width / outer diameter)) and a margin that keeps a rim
// segment between them.
float minPortAngle(const RingDimensions& dimensions);
// The angle (radians, 0 to pi) between two port axes in the XZ plane, as the
// generator measures it.
float portAngleBetween(const glm::vec3& a, const glm::vec3& b);

// An element's local port axis for a direction in the layout's plane: layout
// +x is the local +Z, layout +y the local +X (so the normal +Y is the layout's +z).
glm::vec3 layoutPortAxis(const glm::vec2& direction);
// The port axes of a layout vertex: one per bar at it, in the order of
// layout.bars, each toward the bar's other vertex.
std::vector<glm::vec3> vertexPortAxes(const PlateLayout& layout, int vertex);
// A shaped plate's elements, one per layout vertex (holes: rings, nodes:
// nodes), made from its dimensions; what Catalog::layoutElements gives.
Expected<std::vector<RingElement>> generateLayoutElements(const PlateSpec& plate);

struct RingFile {
    std::string name; // "ring_end.obj"
    std::string text;
};

// ring_end.obj (port -Z), ring_middle.obj (-Z, +Z), ring_angle.obj (-Z, +X).
Expected<std::vector<RingFile>> generateRingFiles(const RingDimensions& dimensions);

// The junctions of the shaped plates (elements with 3 or more ports), one
// file per distinct element: ring_<id>_<hole>.obj or node_<id>_<node>.obj
// (indices from 0, as the layout's bars count them), after the first plate
// that has it; its header names every plate and vertex that use it.
Expected<std::vector<RingFile>> generateJunctionFiles(const std::vector<PlateSpec>& plates);

// The ring and junction files for the built-in plates.json: what rings/ must hold.
Expected<std::vector<RingFile>> generateBuiltinRingFiles();

// Fails (naming the plate) when a plate's thickness, bar width or ring diameter
// differ from the ring meshes it would be built from.
Status checkRingsFit(const PlateSpec& plate, const RingSet& rings);

} // namespace platefit
