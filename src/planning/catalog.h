// The plate catalog (rings/plates.json, embedded; a user file may override it)
// and the ring element meshes the plates are built from (rings/*.obj, embedded).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/expected.h"
#include "geometry/tri_mesh.h"

namespace platefit {

struct PlateSpec {
    std::string article;        // "M-4322"
    std::string description;    // "Modus 2.0 straight plate, 6 holes"
    std::vector<float> pitches; // centre-to-centre distances between neighbouring holes, mm
    float thickness = 1.0f;
    float ringOuterDiameter = 5.0f;
    float holeDiameter = 2.1f;
    float countersinkDiameter = 3.6f;
    float barWidth = 2.0f;

    int holes() const { return static_cast<int>(pitches.size()) + 1; }
    // Sum of pitches + ring outer diameter.
    float overallLength() const;
    // Signed arc length of each hole from the plate's centre (the middle of the
    // hole pattern), ascending.
    std::vector<float> holeOffsets() const;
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

private:
    Catalog(std::vector<PlateSpec> plates, RingSet rings);

    std::vector<PlateSpec> m_plates;
    RingSet m_rings;
};

} // namespace platefit
