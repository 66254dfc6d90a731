// The plate catalog (rings/plates.json, embedded; a user file may override it)
// and the ring element meshes the plates are built from (rings/*.obj, embedded).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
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

// A plate as it is made, flat: its holes and the junctions without a hole
// (nodes) in the plate's own plane, mm, +x its axis (the direction the wheel
// turns), the origin its centre; bars join them. Vertices are numbered holes
// first, then nodes. The bars form a tree (catalog_io checks it).
struct PlateLayout {
    std::vector<glm::vec2> holes;
    std::vector<glm::vec2> nodes;
    std::vector<std::array<int, 2>> bars; // vertex indices

    int vertices() const { return static_cast<int>(holes.size() + nodes.size()); }
    bool isNode(int vertex) const { return vertex >= static_cast<int>(holes.size()); }
    glm::vec2 vertex(int index) const;
    bool operator==(const PlateLayout&) const = default;
};

struct PlateSpec {
    std::string id;                     // "M-4322", "L4-left": what --plate, the plan and messages name it by
    std::optional<std::string> article; // the vendor's number; none until it is filled in
    std::string group = "straight";     // the viewer's plate list: "straight", "L", "T/Y/X", "curved"
    std::string description;            // "Modus 2.0 straight plate, 6 holes"
    // A straight plate's centre-to-centre distances between neighbouring holes,
    // mm; empty for a shaped plate.
    std::vector<float> pitches;
    // Every plate's: a straight plate's is its row of holes along x, centred.
    PlateLayout layout;
    float thickness = 1.0f;
    float ringOuterDiameter = 5.0f;
    float holeDiameter = 2.1f;
    float countersinkDiameter = 3.6f;
    float barWidth = 2.0f;
    PlateSystem system;

    bool straight() const { return !pitches.empty(); }
    int holes() const { return static_cast<int>(layout.holes.size()); }
    // A straight plate: sum of pitches + ring outer diameter. A shaped one: the
    // widest distance between two of its holes + ring outer diameter.
    float overallLength() const;
    // A straight plate's: signed arc length of each hole from the plate's centre
    // (the middle of the hole pattern), ascending.
    std::vector<float> holeOffsets() const;
    // Where the plate's middle is, as an offset like holeOffsets(): the middle of
    // the bridge at the centre (0 for an even number of holes; M-4320's long
    // bridge), or of the bridge after the middle hole of an odd plate.
    float middleOffset() const;
};

// The straight plate's layout: its holes along x at holeOffsets(), each joined to the next.
PlateLayout straightLayout(const std::vector<float>& pitches);

// The layout mirrored across its axis (y to -y): an L plate for the other side.
PlateLayout mirroredLayout(const PlateLayout& layout);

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
    // By id or by article number.
    const PlateSpec* find(const std::string& name) const;
    // The plate whose layout is this one's mirrored (L4-left for L4-right), if
    // the catalog has one other than the plate itself.
    const PlateSpec* mirrorOf(const PlateSpec& plate) const;
    // A shaped plate's ring elements, one per vertex of its layout (holes, then
    // nodes), made from its dimensions: element v has one port per bar at v,
    // in the order of layout.bars, each along the bar's direction in the
    // plate's plane (layout +x is the element's local +Z, layout +y its +X).
    // None for a straight plate (it is built of rings()) or one not in this catalog.
    const std::vector<RingElement>* layoutElements(const PlateSpec& plate) const;
    const RingSet& rings() const { return m_rings; }
    const PathLimits& path() const { return m_settings.path; }
    const FitThresholds& fit() const { return m_settings.fit; }

private:
    Catalog(std::vector<PlateSpec> plates, CatalogSettings settings, RingSet rings,
            std::map<std::string, std::vector<RingElement>> layoutElements);

    std::vector<PlateSpec> m_plates;
    CatalogSettings m_settings;
    RingSet m_rings;
    std::map<std::string, std::vector<RingElement>> m_layoutElements; // by plate id
};

} // namespace platefit
