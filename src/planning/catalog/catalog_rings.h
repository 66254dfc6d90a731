// Ring elements made from the catalog's dimensions: the geometry that
// platefit_ring_generator writes into rings/, and the check that a plate's
// dimensions are those its rings were made with.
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

struct RingFile {
    std::string name; // "ring_end.obj"
    std::string text;
};

// ring_end.obj (port -Z), ring_middle.obj (-Z, +Z), ring_angle.obj (-Z, +X).
Expected<std::vector<RingFile>> generateRingFiles(const RingDimensions& dimensions);

// The ring files for the built-in plates.json: what rings/ must hold.
Expected<std::vector<RingFile>> generateBuiltinRingFiles();

// Fails (naming the plate) when a plate's thickness, bar width or ring diameter
// differ from the ring meshes it would be built from.
Status checkRingsFit(const PlateSpec& plate, const RingSet& rings);

} // namespace platefit
