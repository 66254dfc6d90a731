// The plate catalog (rings/plates.json, embedded; a user file may override it)
// and the ring element meshes the plates are built from (rings/*.obj, embedded).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"
#include "mesh/tri_mesh.h"

namespace platefit {

// What the plates of one system share: their screws and how tightly they bend.
// A screw's length is measured from the plate's underside to its tip (the head
// sits in the countersink).
struct PlateSystem {
    std::string name = "default";
    float screwDiameter = 2.0f;
    std::vector<float> screwLengths{4.0f, 5.0f, 6.0f, 7.0f, 8.0f}; // ascending, mm
    float minBendRadius = 3.0f; // the smallest radius the plate is bent to, mm
};

// How far the path crosses a gap in the bone (a fracture, a hole) before it
// gives up: a plate spans no more than this.
struct PathLimits {
    float maxSpan = 10.0f; // mm
};

// The thresholds of the fit's verdict, a surgeon's to change. `fits` needs all
// of the fits* limits met and every hole on bone; `does not fit` is any fail*
// limit exceeded or a hole with no bone; anything between is `check`. A plate
// across a fracture line is `check` at best with too few screws on a side of
// it or a hole too close to it.
struct FitThresholds {
    float fitsMaxGap = 1.5f;          // largest plate-bone gap, mm
    float fitsMaxBendDeg = 15.0f;     // largest bend of one bridge
    float fitsMaxPenetration = 0.05f; // deepest point of the plate inside the bone, mm
    float failBendDeg = 45.0f;
    float failPenetration = 0.3f;
    float holeMaxGap = 2.0f;      // a hole farther than this from bone along its screw axis is not on bone
    float screwBoneMargin = 0.5f; // a screw's tip stays this far inside the bone, mm
    // Across a fracture line: at least this many screws in each fragment, and
    // no hole's rim closer to the line than this (mm).
    int minScrewsPerSide = 2;
    float minHoleToFracture = 2.0f;
};

// The catalog-wide settings of plates.json, beside its plates.
struct CatalogSettings {
    PathLimits path;
    FitThresholds fit;
};

struct PlateSpec {
    std::string article;        // "M-4322"
    std::string description;    // "Modus 2.0 straight plate, 6 holes"
    std::vector<float> pitches; // centre-to-centre distances between neighbouring holes, mm
    float thickness = 1.0f;
    float ringOuterDiameter = 5.0f;
    float holeDiameter = 2.1f;
    float countersinkDiameter = 3.6f;
    float barWidth = 2.0f;
    PlateSystem system;

    int holes() const { return static_cast<int>(pitches.size()) + 1; }
    // Sum of pitches + ring outer diameter.
    float overallLength() const;
    // Signed arc length of each hole from the plate's centre (the middle of the
    // hole pattern), ascending.
    std::vector<float> holeOffsets() const;
    // Where the plate's middle is, as an offset like holeOffsets(): the middle of
    // the bridge at the centre (0 for an even number of holes; M-4320's long
    // bridge), or of the bridge after the middle hole of an odd plate.
    float middleOffset() const;
};

// An open rectangular loop of four vertices where a bridge joins a ring.
struct RingPort {
    std::string name;                    // "port_-z"
    glm::vec3 direction{0};              // outward, in the ring's local frame
    std::array<std::uint32_t, 4> loop{}; // vertex indices into the ring mesh
};

// A ring element in its local frame: centre at the origin, bottom face on y = 0,
// top on y = thickness, plate normal +Y, ports as named.
struct RingElement {
    TriMesh mesh;
    std::vector<RingPort> ports;
};

struct RingSet {
    RingElement end;    // one port, -Z
    RingElement middle; // ports -Z and +Z
    RingElement angle;  // ports -Z and +X (L-shaped plates)
};

class Catalog {
public:
    // The catalog and rings built into the program.
    static Expected<Catalog> builtin();
    // A user's plates.json (rings stay the built-in ones).
    static Expected<Catalog> fromFile(const std::filesystem::path& path);

    const std::vector<PlateSpec>& plates() const { return m_plates; }
    const PlateSpec* find(const std::string& article) const;
    const RingSet& rings() const { return m_rings; }
    const PathLimits& path() const { return m_settings.path; }
    const FitThresholds& fit() const { return m_settings.fit; }

private:
    Catalog(std::vector<PlateSpec> plates, CatalogSettings settings, RingSet rings);

    std::vector<PlateSpec> m_plates;
    CatalogSettings m_settings;
    RingSet m_rings;
};

} // namespace platefit
